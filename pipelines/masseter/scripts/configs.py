#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-run configs of the masseter study from config/study.json (the one place the distribution
table lives): fibre-track seeds per side, innervate per distribution and side; lists names."""
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def mirror(p, side):
    return [-p[0], p[1], p[2]] if side == "right" else list(p)


def load(path):
    with open(path) as f:
        return json.load(f)


def write(path, obj):
    write_text(path, json.dumps(obj, indent=2) + "\n")


def distribution(study, name, path):
    dist = [d for d in study["distributions"] if d["name"] == name]
    if not dist:
        sys.exit("configs.py: no distribution '%s' in %s" % (name, path))
    return dist[0]


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: configs.py list|fibre-track|innervate|seed|first STUDY ...")
    what, study = argv[1], load(argv[2])
    if what == "list":
        print(" ".join(d["name"] for d in study["distributions"]))
    elif what == "fibre-track":  # STUDY SIDE SMALL OUT
        side, small, out = argv[3], argv[4] == "1", argv[5]
        sp = study["seed_planes"]
        planes = []
        for p in sp["planes"]:
            q = {k: v for k, v in p.items() if k != "doc"}
            for k in ("axis", "centre"):
                if k in q:
                    q[k] = mirror(q[k], side)
            planes.append(q)
        write(out, {"planes": planes, "spacing": sp["spacing_small"] if small else sp["spacing"]})
    elif what == "first":  # STUDY OUT: the study with its first distribution only (convergence)
        write(argv[3], dict(study, distributions=study["distributions"][:1]))
    elif what == "seed":  # STUDY DIST: the innervation seed of a distribution
        print(distribution(study, argv[3], argv[2]).get("seed", 1))
    elif what == "innervate":  # STUDY DIST SIDE OUT
        name, side, out = argv[3], argv[4], argv[5]
        d = distribution(study, name, argv[2])
        cfg = {k: v for k, v in study["innervation"].items() if k != "doc"}
        for k in ("R", "delta_R", "D", "delta_D"):
            cfg[k] = d[k]
        cfg["anchor"] = mirror(study["anchors"][d["anchor"]], side)
        write(out, cfg)
    else:
        sys.exit("configs.py: unknown command " + what)


if __name__ == "__main__":
    main(sys.argv)
