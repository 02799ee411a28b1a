#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""out/report.md: one page with the distribution table, the results beside the method's Table 2,
the summary, the support-model comparison of distribution 1 (when the model reports several) and
the figures of the masseter study."""
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def main(study_path, out, dists):
    study = json.load(open(study_path))
    lines = ["# Masseter static bite: results", "",
             "Both masseters, %d motor-unit territory distributions and the spatially constant status quo, "
             "the same ramp-hold-ramp activity (peak drive 0.375 at 0.25-0.35 s); bite force at the right molar "
             "of a rigid mandible. Frame: +x left, -y anterior, +z superior; angle 0 deg anterior, -90 deg left." %
             len(study["distributions"]), "", "## Distributions (config/study.json)", "",
             "| n | R [m] | Delta_R [m] | D [m] | Delta_D [m] | anchor | predicted | what |",
             "|---|---|---|---|---|---|---|---|"]
    for d in study["distributions"]:
        lines.append("| %s | %g | %g | %g | %g | %s | %s | %s |" % (d["name"], d["R"], d["delta_R"], d["D"], d["delta_D"],
                                                                d["anchor"], d["predicted"], d.get("doc", "")))
    lines += ["", "## Beside the method's Table 2 (table2.md)", "", open(os.path.join(out, "table2.md")).read().rstrip(),
              "", "## Summary (summary.csv)", "", open(os.path.join(out, "summary.md")).read().rstrip(), ""]
    first = study["distributions"][0]["name"]
    models = json.load(open(os.path.join(out, first, "bite.json"))).get("models", {})
    if len(models) > 1:  # a rigid mandible under several support models (MODEL=parametric)
        lines += ["## Support models (distribution %s, peak bite force)" % first, "",
                  "| model | peak [N] | angle [deg] | F_LR [N] | F_PA [N] | F_CC [N] |", "|---|---|---|---|---|---|"]
        for name, m in models.items():
            lines.append("| %s | %.4g | %.4g | %.4g | %.4g | %.4g |" % (name, m["magnitude_N"], m["angle_deg"], m["F_LR_N"],
                                                                     m["F_PA_N"], m["F_CC_N"]))
        angles = [m["angle_deg"] for m in models.values()]
        lines += ["", "Angle difference between the support models: %.3g deg." % (max(angles) - min(angles)), ""]
    lines += ["## Figures", "", "Fig. 6 (method): bite force over time", "", "![bite force](fig/bite-force.png)", "",
              "Fig. 7 (method): activity on the section at peak", "", "![activation](fig/activation.png)", ""]
    lines += ["![territory %s](fig/territory-%s.png)" % (d, d) for d in dists]
    write_text(os.path.join(out, "report.md"), "\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
