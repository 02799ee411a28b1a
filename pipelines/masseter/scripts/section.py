#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Activation alpha_m at peak bite force where the fibres are seeded: reads fe-solve's ParaView
view (result.pvd + ASCII .vtu), takes the kept step nearest the peak time in bite.json and gives
every seed of fibres.csv (metrics territory) the alpha_m of the cell whose centroid is nearest;
writes u_m,v_m,alpha_m,seed_plane in the territory figure's cross-section coordinates."""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from atomic_write import write_text  # noqa: E402


def floats(el):
    return [float(x) for x in el.text.split()]


def main(pvd, bite_json, fibres_csv, out):
    peak_t = json.load(open(bite_json))["peak"]["time_s"]
    sets = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]
    if not sets:
        sys.exit("section.py: %s lists no data sets" % pvd)
    t, vtu = min(sets, key=lambda s: abs(s[0] - peak_t))
    root = ET.parse(os.path.join(os.path.dirname(pvd), vtu)).getroot()
    piece = root.find(".//Piece")
    pts = floats(piece.find("Points/DataArray"))
    arrays = {a.get("Name"): a for a in piece.iter("DataArray")}
    conn = [int(x) for x in arrays["connectivity"].text.split()]
    offs = [int(x) for x in arrays["offsets"].text.split()]
    alpha = floats(arrays["alpha_m"])
    centroids, start = [], 0
    for end in offs:
        ids = conn[start:end]
        start = end
        centroids.append([sum(pts[3 * i + j] for i in ids) / len(ids) for j in range(3)])
    rows = []
    with open(fibres_csv) as f:
        for r in csv.DictReader(f):
            x = [float(r["x_m"]), float(r["y_m"]), float(r["z_m"])]
            c = min(range(len(centroids)), key=lambda k: math.dist(x, centroids[k]))
            rows.append((float(r["u_m"]), float(r["v_m"]), alpha[c], r.get("seed_plane", "all")))
    text = "# step at t = %.6g s (peak bite force at %.6g s)\nu_m,v_m,alpha_m,seed_plane\n" % (t, peak_t)
    write_text(out, text + "".join("%.6g,%.6g,%.6g,%s\n" % row for row in rows))


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit("usage: section.py RESULT.pvd BITE.json FIBRES.csv OUT.csv")
    main(*sys.argv[1:5])
