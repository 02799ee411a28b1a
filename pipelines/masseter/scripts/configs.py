#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-run configs of the masseter study from config/study.json (the one place the distribution
table lives): fibre-track seeds per side, innervate per distribution and side; lists names.
Every command first checks the table: each distribution needs the method's Table 1 parameters
(R, delta_R, D, delta_D [m], positive), an anchor of `anchors` and the behaviour predicted before
the run (`predicted`: posterior, anterior or switching); a table without them is refused with one
line and exit status 2."""
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def mirror(p, side):
    return [-p[0], p[1], p[2]] if side == "right" else list(p)


METHOD_KEYS = ("R", "delta_R", "D", "delta_D")
BEHAVIOURS = ("posterior", "anterior", "switching")
RESERVED = ("const", "max")  # the status quo and the maximal bite


def refuse(path, message):
    sys.stderr.write("configs.py: error: %s: %s\n" % (path, message))
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        refuse(path, "cannot read the distribution table (%s)" % str(e).splitlines()[0])


def check(study, path):
    """The distribution table has what the method's Table 1 and the study need."""
    dists = study.get("distributions") if isinstance(study, dict) else None
    if not isinstance(dists, list) or not dists:
        refuse(path, "expected a non-empty list 'distributions'")
    anchors = study.get("anchors", {})
    names = set()
    for i, d in enumerate(dists):
        name = d.get("name") if isinstance(d, dict) else None
        if not isinstance(name, str) or not name or " " in name or name in RESERVED or name in names:
            refuse(path, "distribution %d: expected a unique 'name' without spaces, not const or max" % (i + 1))
        names.add(name)
        for k in METHOD_KEYS:
            v = d.get(k)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
                refuse(path, "distribution '%s': key '%s' missing or not a positive length in m (the method's Table 1 "
                       "keys are %s)" % (name, k, ", ".join(METHOD_KEYS)))
        if d.get("anchor") not in anchors:
            refuse(path, "distribution '%s': key 'anchor' must name one of 'anchors' (%s)" %
                   (name, ", ".join(sorted(anchors)) or "none given"))
        if d.get("predicted") not in BEHAVIOURS:
            refuse(path, "distribution '%s': key 'predicted' (the behaviour expected before the run) must be one of %s" %
                   (name, ", ".join(BEHAVIOURS)))
    b = study.get("behaviour", {}).get("min_force_fraction") if isinstance(study.get("behaviour"), dict) else None
    if isinstance(b, bool) or not isinstance(b, (int, float)) or not 0 <= b < 1:
        refuse(path, "expected 'behaviour': {'min_force_fraction': a number in [0, 1)}")
    return study


def write(path, obj):
    write_text(path, json.dumps(obj, indent=2) + "\n")


def distribution(study, name, path):
    dist = [d for d in study["distributions"] if d["name"] == name]
    if not dist:
        sys.exit("configs.py: no distribution '%s' in %s" % (name, path))
    return dist[0]


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: configs.py list|fibre-track|innervate|innervate-rule|seed|fraction|first STUDY ...")
    what, study = argv[1], check(load(argv[2]), argv[2])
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
    elif what == "fraction":  # STUDY: the force fraction above which a bite's direction counts
        print(study["behaviour"]["min_force_fraction"])
    elif what == "first":  # STUDY OUT: the study with its first distribution only (convergence)
        write(argv[3], dict(study, distributions=study["distributions"][:1]))
    elif what == "seed":  # STUDY DIST: the innervation seed of a distribution
        print(distribution(study, argv[3], argv[2]).get("seed", 1))
    elif what == "innervate-rule":  # STUDY DIST SIDE ANCHOR_JSON OUT: the anchor a rule of ANCHOR_JSON (the jaw)
        name, side, out = argv[3], argv[4], argv[6]
        d = distribution(study, name, argv[2])
        cfg = {k: v for k, v in study["innervation"].items() if k != "doc"}
        for k in METHOD_KEYS:
            cfg[k] = d[k]
        rule = load(argv[5])["anchor"]
        cfg["anchor"] = json.loads(json.dumps(rule).replace("{side}", side))
        write(out, cfg)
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
