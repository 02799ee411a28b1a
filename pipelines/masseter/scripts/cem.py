# SPDX-License-Identifier: GPL-3.0-or-later
"""The masseter's CEM comparison (cem.mk).

  cem.py config ACTIVITY.json CEM.json OUT.json POOL.json
                                                   the study's activity config with CEM.json's keys
                                                   over it (OUT, for mu-activity fibres) and the same
                                                   without the fibres section (POOL, for mu-activity)
  cem.py summary DIR RUN ...                       DIR/force-RUN.{json,csv} of every run and the
                                                   cost lines of DIR/activation-*.log into
                                                   DIR/summary.json and DIR/bite-force.csv (with
                                                   the relaxation: |F| down through 0.75 and 0.5
                                                   of the peak after it, null beyond the run)
"""
import csv
import io
import json
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402

KEYS = ["peak_force_N", "time_to_force_s", "emd_s", "time_of_peak_s", "first_stimulus_s"]
# mu-activity fibres' last stderr line: fibres, simulated, nodes, node-steps, seconds.
COST = re.compile(r"(\d+) fibres \((\w+), (\d+) simulated\), (\d+) nodes, (\d+) node-steps in ([0-9.eE+-]+) s"
                  r"(?: \(([0-9.eE+-]+) s CPU)?")


def merge(base, over):
    out = dict(base)
    for k, v in over.items():
        if k == "doc":
            continue
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def config(activity, cem, out, pool):
    with open(activity) as f:
        a = json.load(f)
    with open(cem) as f:
        c = json.load(f)
    merged = merge(a, c)
    write_text(out, json.dumps(merged, indent=1) + "\n")
    merged.pop("fibres", None)
    write_text(pool, json.dumps(merged, indent=1) + "\n")


def cost(path):
    with open(path) as f:
        for line in reversed(f.read().splitlines()):
            m = COST.search(line)
            if m:
                return {"fibres": int(m.group(1)), "simulated": int(m.group(3)), "nodes": int(m.group(4)),
                        "node_steps": int(m.group(5)), "wall_s": float(m.group(6)),
                        "cpu_s": float(m.group(7)) if m.group(7) else None,
                        "ns_cpu_per_node_step": 1e9 * float(m.group(7)) / max(1, int(m.group(5)))
                        if m.group(7) else None}
    sys.exit("cem.py: %s has no cost line of mu-activity fibres" % path)


def relaxation(rows, peak, fraction):
    """The time [s] at which |F| falls through fraction * peak after its peak (linear between
    samples; None while it stays above): the relaxation, where a propagating and an instantaneous
    activation can differ as in the rise."""
    t = [float(r["time_s"]) for r in rows]
    f = [float(r["force_N"]) for r in rows]
    k = max(range(len(f)), key=lambda i: f[i])
    level = fraction * peak
    for i in range(k + 1, len(f)):
        if f[i] < level <= f[i - 1]:
            return t[i - 1] + (f[i - 1] - level) / (f[i - 1] - f[i]) * (t[i] - t[i - 1])
    return None


def summary(folder, runs):
    out, series = {}, {}
    for r in runs:
        with open(os.path.join(folder, "force-%s.json" % r)) as f:
            m = json.load(f)
        out[r] = {k: m[k] for k in KEYS}
        with open(os.path.join(folder, "force-%s.csv" % r)) as f:
            series[r] = list(csv.DictReader(f))
        for name, fraction in (("relaxation_to_75_s", 0.75), ("half_relaxation_s", 0.5)):
            out[r][name] = relaxation(series[r], m["peak_force_N"], fraction)
        out[r]["final_force_N"] = float(series[r][-1]["force_N"])
    for case in ("central", "instantaneous"):
        out["cem-" + case]["cost"] = cost(os.path.join(folder, "activation-%s.log" % case))
    for key, (a, b, what) in {
            "cem_delay_of_time_to_force_s": ("cem-central", "cem-instantaneous", "time_to_force_s"),
            "cem_delay_of_emd_s": ("cem-central", "cem-instantaneous", "emd_s"),
            "cem_delay_of_relaxation_to_75_s": ("cem-central", "cem-instantaneous", "relaxation_to_75_s"),
            "cem_delay_of_half_relaxation_s": ("cem-central", "cem-instantaneous", "half_relaxation_s"),
            "cem_instantaneous_minus_homogenised_time_to_force_s": ("cem-instantaneous", "homogenised",
                                                                     "time_to_force_s")}.items():
        if a in out and b in out and out[a][what] is not None and out[b][what] is not None:
            out[key] = out[a][what] - out[b][what]
    grid = [row["time_s"] for row in series[runs[0]]]
    for r in runs[1:]:
        if [row["time_s"] for row in series[r]] != grid:
            sys.exit("cem.py: the force series of %s and %s have different time grids" % (runs[0], r))
    write_text(os.path.join(folder, "summary.json"), json.dumps(out, indent=2) + "\n")
    text = io.StringIO()
    w = csv.writer(text)
    w.writerow(["time_s"] + [r + "_N" for r in runs])
    for k, t in enumerate(grid):
        w.writerow([t] + [series[r][k]["force_N"] for r in runs])
    write_text(os.path.join(folder, "bite-force.csv"), text.getvalue())


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "config":
        config(*sys.argv[2:])
    elif len(sys.argv) >= 4 and sys.argv[1] == "summary":
        summary(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(__doc__)
