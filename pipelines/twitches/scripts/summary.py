#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Per-unit twitch peaks from the pipeline's CSVs: time to peak, peak alpha, and the twitch force
# alpha_i IR_i at Eq. 9's nominal sizes relative to unit 1, and the time at which the twitch has
# fallen to half its peak (calibrated and uniform amplitudes).
import csv
import sys


def peaks(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    cols = [i for i, h in enumerate(head) if h.startswith("alpha_")]
    out = []
    for c in cols:
        k = max(range(len(data)), key=lambda r: data[r][c])
        half = next((data[r][0] for r in range(k, len(data)) if data[r][c] < 0.5 * data[k][c]), float("nan"))
        out.append((data[k][0], data[k][c], half))
    return out


def size(i, n=50, first=8.0, ratio=53.0 / 8.0):
    return first * ratio ** ((i - 1) / (n - 1))


cal, uni = peaks(sys.argv[1]), peaks(sys.argv[2])
print("unit  ttp_ms(cal)  half_relax_ms(cal)  alpha(cal)  force/unit1(cal)  ttp_ms(uni)  half_relax_ms(uni)  alpha(uni)  force/unit1(uni)")
for i in (1, 10, 25, 34, 50):
    c, u = cal[i - 1], uni[i - 1]
    fc = c[1] * size(i) / (cal[0][1] * size(1))
    fu = u[1] * size(i) / (uni[0][1] * size(1))
    print("%4d  %11.1f  %18.1f  %10.4f  %16.2f  %11.1f  %18.1f  %10.4f  %16.2f"
          % (i, 1e3 * c[0], 1e3 * c[2], c[1], fc, 1e3 * u[0], 1e3 * u[2], u[1], fu))
