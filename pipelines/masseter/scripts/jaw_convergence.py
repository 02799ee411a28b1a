#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Mesh convergence of the finite-element jaw: the maximal bite at the end of the run (alpha 1 with
# config/jaw/fe.json; magnitude, components, angles), each head's pull at its origin and each
# head's fibre angles at every cell size; a Markdown table on stdout and in OUT/convergence.md.
import json
import math
import sys

HEADS = ("left_superficial", "left_deep", "right_superficial", "right_deep")


def main():
    out, sizes = sys.argv[1], sys.argv[2:]
    rows = ["| size mm | bite N | F_LR N | F_PA N | F_CC N | horizontal deg | elevation deg | "
            "origins N (L sup, L deep, R sup, R deep) | "
            "fibres sagittal/frontal deg (L sup, L deep, R sup, R deep) |",
            "|---|---|---|---|---|---|---|---|---|"]
    for s in sizes:
        b = json.load(open(f"{out}/conv-{s}/max/bite.json"))["peak"]
        a = json.load(open(f"{out}/conv-{s}/angles.json"))["heads"]
        ang = ", ".join(f"{a[h]['fibres']['sagittal_deg']:.1f}/{a[h]['fibres']['frontal_deg']:.1f}" for h in HEADS)
        pull = ", ".join(f"{math.hypot(*b['reactions_at_peak_N'][h + '_origin']):.1f}" for h in HEADS)
        rows.append(f"| {float(s) * 1e3:g} | {b['magnitude_N']:.2f} | {b['F_LR_N']:.2f} | {b['F_PA_N']:.2f} | "
                    f"{b['F_CC_N']:.2f} | {b['angle_deg']:.2f} | {b['elevation_deg']:.2f} | {pull} | {ang} |")
    text = "\n".join(rows) + "\n"
    with open(f"{out}/convergence.md", "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
