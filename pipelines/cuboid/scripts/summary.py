# SPDX-License-Identifier: GPL-3.0-or-later
"""Joins the two `metrics force` summaries into summary.json and the two force series into one CSV."""
import csv
import io
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def main(out_json, out_csv, inst_json, prop_json, inst_csv, prop_csv):
    keys = ["peak_force_N", "time_to_force_s", "emd_s", "time_of_peak_s", "first_stimulus_s"]
    summary = {}
    for name, path in (("instantaneous", inst_json), ("propagating", prop_json)):
        with open(path) as f:
            m = json.load(f)
        summary[name] = {k: m[k] for k in keys}
    summary["delay_of_time_to_force_s"] = (summary["propagating"]["time_to_force_s"]
                                           - summary["instantaneous"]["time_to_force_s"])
    write_text(out_json, json.dumps(summary, indent=2) + "\n")
    series = []
    for path in (inst_csv, prop_csv):
        with open(path) as f:
            series.append([row for row in csv.DictReader(f)])
    if [r["time_s"] for r in series[0]] != [r["time_s"] for r in series[1]]:
        sys.exit("summary.py: the two force series have different time grids")
    text = io.StringIO()
    w = csv.writer(text)
    w.writerow(["time_s", "instantaneous_N", "propagating_N"])
    for a, b in zip(*series):
        w.writerow([a["time_s"], a["force_N"], b["force_N"]])
    write_text(out_csv, text.getvalue())


if __name__ == "__main__":
    main(*sys.argv[1:7])
