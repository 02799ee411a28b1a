# SPDX-License-Identifier: GPL-3.0-or-later
# The jaw's molar reaction (finite-element mandible) beside the rigid-mandible bite computed on the
# same muscle loads (metrics bite on both heads' origin reactions), per run: out/rigid.md, rigid.json.
# Usage: jaw_rigid.py OUT RUN...
import json
import os
import sys

KEYS = ("magnitude_N", "F_LR_N", "F_PA_N", "F_CC_N", "angle_deg", "time_s")


def peak(path, model=None):
    with open(path) as f:
        j = json.load(f)
    p = j["models"][model] if model else j["peak"]
    return {k: p[k] for k in KEYS}


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    with open(os.path.join(out, runs[0], "bite-rigid.json")) as f:
        models = list(json.load(f)["models"])
    table = {}
    for r in runs:
        table[r] = {"fe": peak(os.path.join(out, r, "bite.json"))}
        for m in models:
            table[r][m] = peak(os.path.join(out, r, "bite-rigid.json"), m)
    name = {"const": "status quo", "max": "maximal bite"}
    lines = ["| run | finite-element jaw: \\|F\\| N, F_LR / F_PA / F_CC N, horizontal deg | " +
             " | ".join(f"rigid mandible ({m}): \\|F\\| N, F_LR / F_PA / F_CC N, horizontal deg" for m in models) + " |",
             "|---|---|" + "---|" * len(models)]
    for r in runs:
        cells = []
        for m in ["fe"] + models:
            p = table[r][m]
            cells.append(f"{p['magnitude_N']:.1f}, {p['F_LR_N']:.1f} / {p['F_PA_N']:.1f} / {p['F_CC_N']:.1f}, "
                         f"{p['angle_deg']:.1f}")
        lines.append(f"| {name.get(r, r)} | " + " | ".join(cells) + " |")
    tmp = os.path.join(out, "rigid.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, os.path.join(out, "rigid.md"))
    tmp = os.path.join(out, "rigid.json.tmp")
    with open(tmp, "w") as f:
        json.dump(table, f, indent=1)
    os.replace(tmp, os.path.join(out, "rigid.json"))


if __name__ == "__main__":
    main()
