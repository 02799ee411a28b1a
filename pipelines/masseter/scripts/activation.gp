# SPDX-License-Identifier: GPL-3.0-or-later
# The method's Fig. 7: the activity on the right masseter's section at peak bite force, one panel
# per run on one colour scale, from <dir>/<run>/activation.csv (scripts/section.py).
set terminal pngcairo size 1500,1300 font ",10"
set output out
set datafile separator ","
set datafile columnheaders
n = words(runs)
cols = ceil(sqrt(n))
set multiplot layout ceil(1.0 * n / cols),cols title "Activity alpha at peak bite force on the right masseter's section (method: Fig. 7); u, v on the section"
set size ratio -1
unset key
set palette defined (0 "#e0e0e0", 0.25 "#fee090", 0.5 "#fdae61", 1 "#a50026")
set cbrange [0:1]
set xlabel "u [mm]"; set ylabel "v [mm]"
# Tics every 5 mm: at 2 mm the narrow jaw section's labels run into each other.
set xtics 5
do for [r in runs] {
  set title (r eq "const" ? "status quo" : (r eq "max" ? "maximal bite (every unit tetanic)" : "distribution ".r))
  plot dir."/".r."/activation.csv" using (column("u_m")*1e3):(column("v_m")*1e3):"alpha" with points pt 5 ps 0.8 lc palette
}
unset multiplot
