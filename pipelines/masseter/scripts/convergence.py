#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""convergence.md/.csv: peak bite force and its angle of one distribution and the status quo at
several cell sizes (the sub-studies in OUT/conv-<cell>/), and their change from the finest."""
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def main(out, first, cells):
    rows = []
    for c in cells:
        for run in (first, "const"):
            peak = json.load(open(os.path.join(out, "conv-" + c, run, "bite.json")))["peak"]
            rows.append((float(c), run, peak["magnitude_N"], peak["angle_deg"]))
    finest = min(float(c) for c in cells)
    ref = {r[1]: r for r in rows if r[0] == finest}
    csv = "cell_m,run,peak_force_N,angle_deg,force_change_pct,angle_change_deg\n"
    md = ("| cell [mm] | run | peak force [N] | angle [deg] | force vs finest [%] | angle vs finest [deg] |\n"
          "|---|---|---|---|---|---|\n")
    for cell, run, f, a in rows:
        df = 100.0 * (f - ref[run][2]) / ref[run][2]
        da = a - ref[run][3]
        csv += "%g,%s,%.6g,%.6g,%.4g,%.4g\n" % (cell, run, f, a, df, da)
        md += "| %g | %s | %.4g | %.4g | %+.3g | %+.3g |\n" % (cell * 1e3, "status quo" if run == "const" else run, f, a, df, da)
    for name, text in (("convergence.csv", csv), ("convergence.md", md)):
        write_text(os.path.join(out, name), text)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
