#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The activity on the right masseter's section at the peak bite force (the method's Fig. 7),
from the per-run files any model provides: the peak time of bite.json, the seeds of fibres.csv
(metrics territory: u_m, v_m on the section, the unit of each seed) and the activity CSV of
mu-activity (time_s, drive, alpha_1..alpha_N) at the sample nearest the peak. Before
homogenisation, as the method's territory metrics are.

  section.py units   BITE.json FIBRES.csv ACTIVITY.csv OUT.csv   each seed its unit's alpha_i
  section.py uniform BITE.json FIBRES.csv ACTIVITY.csv OUT.csv   each seed the one alpha (status
                                                                 quo, maximal bite)
Writes u_m,v_m,alpha,seed_plane."""
import csv
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def activity_at(path, t):
    """The activity row nearest time t: (its time, [alpha_1, ...])."""
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    header, data = rows[0], rows[1:]
    cols = [i for i, h in enumerate(header) if h.startswith("alpha")]
    if not data or not cols:
        sys.exit("section.py: %s has no alpha columns or no samples" % path)
    row = min(data, key=lambda r: abs(float(r[0]) - t))
    return float(row[0]), [float(row[i]) for i in cols]


def main(mode, bite_json, fibres_csv, activity_csv, out):
    peak_t = json.load(open(bite_json))["peak"]["time_s"]
    t, alpha = activity_at(activity_csv, peak_t)
    rows = []
    with open(fibres_csv) as f:
        for r in csv.DictReader(f):
            if mode == "uniform":
                a = alpha[0]
            else:
                unit = int(r["unit"])
                a = alpha[unit - 1] if unit > 0 else 0.0  # an uninnervated seed is passive
            rows.append((float(r["u_m"]), float(r["v_m"]), a, r.get("seed_plane", "all")))
    text = "# activity at t = %.6g s (peak bite force at %.6g s)\nu_m,v_m,alpha,seed_plane\n" % (t, peak_t)
    write_text(out, text + "".join("%.6g,%.6g,%.6g,%s\n" % row for row in rows))


if __name__ == "__main__":
    if len(sys.argv) != 6 or sys.argv[1] not in ("units", "uniform"):
        sys.exit("usage: section.py units|uniform BITE.json FIBRES.csv ACTIVITY.csv OUT.csv")
    main(*sys.argv[1:6])
