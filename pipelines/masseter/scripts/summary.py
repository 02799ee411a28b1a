#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""summary.csv and summary.md of the masseter study: per distribution the territory parameters
(study.json), the peak bite force (metrics bite; also of the status quo and of the maximal bite,
every unit tetanic), MUNI, MUTA p10/p90, d_c and where the recruited fibres lie per head (metrics
territory); overlap.csv: the Jaccard overlap |A and B| / |A or B| of every two distributions'
recruited fibre sets (right masseter)."""
import csv
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402

HEADER = ["distribution", "R_m", "dR_m", "D_m", "dD_m", "seed", "peak_force_N", "angle_deg", "F_LR_N", "F_PA_N",
          "F_CC_N", "muni", "muta_p10", "muta_p90", "dc_m", "recruited_fibres", "superficial_share",
          "superficial_recruited", "deep_recruited"]


def load(path):
    with open(path) as f:
        return json.load(f)


def fmt(x):
    if x is None:
        return "NA"
    if isinstance(x, str):
        return x
    return "%.6g" % x


def recruited(path):
    with open(path) as f:
        return {int(r["fibre"]) for r in csv.DictReader(f) if r["active"] == "1"}


def heads(terr):
    """Share of the recruited fibres in the superficial head, and each head's recruited fraction."""
    planes = terr.get("seed_planes")
    if not planes or "superficial" not in planes or "deep" not in planes:
        return [None, None, None]
    s, d = planes["superficial"], planes["deep"]
    total = s["active_fibres"] + d["active_fibres"]
    return [s["active_fibres"] / total if total else None, s["active_fibres"] / s["fibres"],
            d["active_fibres"] / d["fibres"]]


def table(header, rows):
    md = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    return md + "".join("| " + " | ".join(fmt(x) for x in r) + " |\n" for r in rows)


def main(study_path, out):
    study = load(study_path)
    rows = []
    # const: the status quo at the same activity; max: every unit tetanic (the maximal bite)
    for d in study["distributions"] + [{"name": "const"}, {"name": "max"}]:
        name = d["name"]
        peak = load(os.path.join(out, name, "bite.json"))["peak"]
        terr = load(os.path.join(out, name, "territory.json")) if name not in ("const", "max") else None
        n_rec = len(recruited(os.path.join(out, name, "fibres.csv"))) if terr else None
        rows.append([name, d.get("R"), d.get("delta_R"), d.get("D"), d.get("delta_D"), d.get("seed"), peak["magnitude_N"],
                     peak["angle_deg"], peak["F_LR_N"], peak["F_PA_N"], peak["F_CC_N"],
                     terr["muni"]["mean"] if terr else None, terr["muta"]["p10"] if terr else None,
                     terr["muta"]["p90"] if terr else None, terr["d_c"]["value_m"] if terr else None, n_rec] +
                    (heads(terr) if terr else [None, None, None]))
    names = [d["name"] for d in study["distributions"]]
    sets = {n: recruited(os.path.join(out, n, "fibres.csv")) for n in names}
    overlap = [[a] + [len(sets[a] & sets[b]) / max(1, len(sets[a] | sets[b])) for b in names] for a in names]
    write_text(os.path.join(out, "summary.csv"), ",".join(HEADER) + "\n" + "".join(",".join(fmt(x) for x in r) + "\n" for r in rows))
    write_text(os.path.join(out, "summary.md"), table(HEADER, rows))
    write_text(os.path.join(out, "overlap.csv"), ",".join(["distribution"] + names) + "\n" +
               "".join(",".join(fmt(x) for x in r) + "\n" for r in overlap))
    write_text(os.path.join(out, "overlap.md"), table(["recruited fibres: Jaccard overlap"] + names,
                                                      [[r[0]] + ["%.2f" % x for x in r[1:]] for r in overlap]))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
