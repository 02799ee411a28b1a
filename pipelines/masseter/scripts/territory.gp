# SPDX-License-Identifier: GPL-3.0-or-later
# Unit territories (colour by unit, cycled so neighbours differ) and unit type (slow unit 1 to
# fast unit 50) over the right masseter's seed cross-section, from metrics territory --fibres-csv.
set terminal pngcairo size 1200,520 font ",11"
set output out
set datafile separator ","
set datafile columnheaders  # columns by name: the CSV may gain columns
set multiplot layout 1,2 title title
set size ratio -1
set xlabel "u [mm]"; set ylabel "v [mm]"
# Tics every 5 mm: at 2 mm the narrow jaw section's labels run into each other.
set xtics 5
unset key
set title "territories (colour: unit, cyclic)"
set palette defined (0 "#1b9e77", 1 "#d95f02", 2 "#7570b3", 3 "#e7298a", 4 "#66a61e", 5 "#e6ab02", 6 "#a6761d", 7 "#666666")
set cbrange [0:8]; unset colorbox
plot in using (column("u_m")*1e3):(column("v_m")*1e3):(column("unit") > 0 ? (int(column("unit"))*5) % 8 : 1/0) with points pt 5 ps 0.45 lc palette
set title "unit type (1 slow ... 50 fast; grey: none)"
set palette defined (1 "#440154", 17 "#3b528b", 33 "#21918c", 42 "#5ec962", 50 "#fde725")
set cbrange [1:50]; set colorbox; set cblabel "motor unit"
plot in using (column("u_m")*1e3):(column("v_m")*1e3):(column("unit") > 0 ? column("unit") : 1/0) with points pt 5 ps 0.45 lc palette, \
     in using (column("u_m")*1e3):(column("unit") > 0 ? 1/0 : column("v_m")*1e3) with points pt 5 ps 0.45 lc rgb "#bbbbbb"
unset multiplot
