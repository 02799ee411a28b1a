#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pinned results of the masseter study: a stored summary (pinned/summary-<full|small>.json) with
a tolerance per quantity, so that a change that moves a bite force, an angle or a territory
metric beyond it fails.

  pin.py check PIN.json SUMMARY.json [--runs "1 6 const"]   exit 0 when every pinned value of the
        given runs (all pinned runs by default) is within its tolerance, 1 listing those that are
        not, 2 on a file that cannot be read
  pin.py update PIN.json SUMMARY.json [--mode TEXT]         store SUMMARY's values as the new pins,
        keeping PIN's tolerances (DEFAULT_TOLERANCES for a new file): on purpose only

A value passes when |value - pinned| <= abs + rel |pinned|; text (the behaviour) must be equal."""
import argparse
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402

# Defaults for a new pin file (its own "tolerances" rule afterwards). The runs are deterministic
# (same inputs and seeds, same bytes); the tolerances absorb what another compiler or -O level
# moves (Newton stops at a residual of 1e-6 N), far below the study's differences (N, degrees).
DEFAULT_TOLERANCES = {
    "magnitude_N": {"abs": 0.05, "rel": 0.002, "doc": "bite force magnitude [N]"},
    "F_LR_N": {"abs": 0.05, "rel": 0.002, "doc": "left-right component [N]"},
    "F_PA_N": {"abs": 0.05, "rel": 0.002, "doc": "posterior-anterior component [N]"},
    "F_CC_N": {"abs": 0.05, "rel": 0.002, "doc": "caudal-cranial component [N]"},
    "horizontal_angle_deg": {"abs": 0.2, "rel": 0, "doc": "horizontal angle [deg]"},
    "vertical_plane_angle_deg": {"abs": 0.2, "rel": 0, "doc": "angle to the vertical plane [deg]"},
    "peak_time_s": {"abs": 0.02, "rel": 0, "doc": "time of the peak bite force [s] (the force plateaus near it)"},
    "muni": {"abs": 0.05, "rel": 0, "doc": "MUNI"},
    "muta_p10": {"abs": 0.001, "rel": 0, "doc": "MUTA 10th percentile"},
    "muta_p90": {"abs": 0.001, "rel": 0, "doc": "MUTA 90th percentile"},
    "dc_mm": {"abs": 0.05, "rel": 0, "doc": "d_c [mm]"},
    "recruited_fibres": {"abs": 0, "rel": 0, "doc": "recruited fibres of the right masseter's section"},
    "behaviour": {"doc": "posterior, anterior or switching: equal"},
}


def fail(message):
    sys.stderr.write("pin.py: error: %s\n" % message)
    sys.exit(2)


def load(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: cannot read the %s (%s)" % (path, what, str(e).splitlines()[0]))


def mismatches(pin, summary, runs):
    """(run, quantity, value, pinned, allowed) of every pinned value out of its tolerance."""
    bad = []
    for run in runs:
        if run not in pin["runs"]:
            fail("run '%s' is not pinned (pinned: %s)" % (run, " ".join(pin["runs"])))
        got = summary["runs"].get(run)
        for q, ref in pin["runs"][run].items():
            if got is None or q not in got:
                bad.append((run, q, "missing", ref, None))
                continue
            v, tol = got[q], pin["tolerances"].get(q)
            if tol is None:
                fail("quantity '%s' has no tolerance in the pin file" % q)
            if isinstance(ref, str) or ref is None or v is None:
                if v != ref:
                    bad.append((run, q, v, ref, None))
            else:
                allowed = tol["abs"] + tol["rel"] * abs(ref)
                if not abs(v - ref) <= allowed:
                    bad.append((run, q, v, ref, allowed))
    return bad


def main():
    ap = argparse.ArgumentParser(description="check or update the masseter study's pinned summary")
    ap.add_argument("what", choices=("check", "update"))
    ap.add_argument("pin")
    ap.add_argument("summary")
    ap.add_argument("--runs", default=None, help="check only these runs (space-separated)")
    ap.add_argument("--mode", default="", help="the run's size mode, stored with the pins")
    a = ap.parse_args()
    summary = load(a.summary, "summary")
    if a.what == "update":
        old = load(a.pin, "pin file") if os.path.exists(a.pin) else {}
        tol = old.get("tolerances", DEFAULT_TOLERANCES)
        runs = {r: {q: v for q, v in vals.items() if q in tol} for r, vals in summary["runs"].items()}
        pin = {"doc": "Pinned masseter study summary (scripts/pin.py): per run the values at the peak bite force; "
                      "a value passes when |value - pinned| <= abs + rel |pinned|. Update on purpose only: "
                      "make pin-update (README).", "mode": a.mode or old.get("mode", ""), "tolerances": tol, "runs": runs}
        write_text(a.pin, json.dumps(pin, indent=1, sort_keys=True) + "\n")
        print("pin.py: %s: %d runs pinned" % (a.pin, len(runs)))
        return
    pin = load(a.pin, "pin file")
    runs = a.runs.split() if a.runs else list(pin["runs"])
    bad = mismatches(pin, summary, runs)
    for run, q, v, ref, allowed in bad:
        print("pin.py: run %s %s = %s, pinned %s%s" % (run, q, v, ref, "" if allowed is None else " (+- %.4g)" % allowed))
    if bad:
        print("pin.py: %d of the pinned values moved beyond their tolerance (%s); if on purpose: make pin-update" %
              (len(bad), a.pin))
        sys.exit(1)
    print("pin.py: %s: %d runs within their tolerances" % (a.pin, len(runs)))


if __name__ == "__main__":
    main()
