#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The bite force's direction as the method records it (Sect. 2.3.3, Step 3: "the angles made by
the bite force vector with the horizontal and vertical planes"), from its components F_LR
(+ left), F_PA (+ anterior), F_CC (+ cranial), whatever model produced them:

- horizontal angle: where the force's horizontal part points, atan2(-F_LR, F_PA): 0 deg anterior,
  -90 deg left, +90 deg right, -180 deg posterior (the project's reading of the method);
- angle to the vertical plane: the angle between the force and the vertical midsagittal plane,
  asin(F_LR / |F|): 0 in the plane, + leaning to the subject's left (medially at the right molar);
- behaviour over a run: posterior or anterior when F_PA keeps its sign wherever |F| is at least a
  fraction of the run's peak, switching when it changes sign there.

  bite_direction.py angles F_LR F_PA F_CC          prints both angles [deg]
  bite_direction.py behaviour FRACTION BITE.csv      prints posterior, anterior, switching or none
  bite_direction.py traces FRACTION OUT TRACES.csv RUN...
      both angles over time of OUT/<run>/bite.csv, NA where |F| < FRACTION x the run's peak
"""
import csv
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def horizontal_angle_deg(lr, pa, cc=0.0):
    a = math.degrees(math.atan2(-lr, pa)) + 0.0  # no -0
    return -180.0 if a >= 180.0 else a  # posterior is -180 deg, as metrics bite writes it


def vertical_plane_angle_deg(lr, pa, cc):
    m = math.sqrt(lr * lr + pa * pa + cc * cc)
    return math.degrees(math.asin(max(-1.0, min(1.0, lr / m)))) if m > 0 else 0.0


def read_trace(path):
    """bite.csv (time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,...) as a list of dicts of floats."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return [{k: float(r[k]) for k in ("time_s", "F_LR_N", "F_PA_N", "F_CC_N", "magnitude_N")} for r in rows]


def behaviour(trace, min_force_fraction):
    """posterior, anterior or switching: the sign of F_PA over the samples with |F| at least
    min_force_fraction of the peak (near zero force the direction means nothing); none when no
    sample qualifies or F_PA is zero throughout."""
    if not trace:
        return "none"
    peak = max(r["magnitude_N"] for r in trace)
    signs = {math.copysign(1, r["F_PA_N"]) for r in trace
             if peak > 0 and r["magnitude_N"] >= min_force_fraction * peak and r["F_PA_N"] != 0}
    if not signs:
        return "none"
    if len(signs) == 2:
        return "switching"
    return "anterior" if signs == {1.0} else "posterior"


def traces(fraction, out, path, runs):
    text = "run,time_s,magnitude_N,horizontal_angle_deg,vertical_plane_angle_deg\n"
    for run in runs:
        trace = read_trace(os.path.join(out, run, "bite.csv"))
        peak = max((r["magnitude_N"] for r in trace), default=0.0)
        for r in trace:
            v = (r["F_LR_N"], r["F_PA_N"], r["F_CC_N"])
            loaded = peak > 0 and r["magnitude_N"] >= fraction * peak
            angles = "%.6g,%.6g" % (horizontal_angle_deg(*v), vertical_plane_angle_deg(*v)) if loaded else "NA,NA"
            text += "%s,%.6g,%.6g,%s\n" % (run, r["time_s"], r["magnitude_N"], angles)
    write_text(path, text)


def main(argv):
    if len(argv) == 5 and argv[1] == "angles":
        v = [float(x) for x in argv[2:5]]
        print("%.12g %.12g" % (horizontal_angle_deg(*v), vertical_plane_angle_deg(*v)))
    elif len(argv) == 4 and argv[1] == "behaviour":
        print(behaviour(read_trace(argv[3]), float(argv[2])))
    elif len(argv) >= 6 and argv[1] == "traces":
        traces(float(argv[2]), argv[3], argv[4], argv[5:])
    else:
        sys.exit("usage: bite_direction.py angles F_LR F_PA F_CC | behaviour FRACTION BITE.csv | traces FRACTION OUT TRACES.csv RUN...")


if __name__ == "__main__":
    main(sys.argv)
