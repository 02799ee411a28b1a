# SPDX-License-Identifier: GPL-3.0-or-later
# The masseter's CEM comparison (cem.mk): bite force |F| at the right molar over the protocol
# (ramp, hold, relaxation), homogenised model against the fibre-resolved model with propagating
# (central) and instantaneous action potentials; one column per run, in order.
# gnuplot -e "in='bite-force.csv'; out='bite-force.png'; runs='homogenised cem-central cem-instantaneous'" cem.gp
set terminal pngcairo size 1100,1250 font ",11"
set output out
set datafile separator ","
set grid
set key top left
name_of(n) = n eq "homogenised" ? "homogenised (Eq. 7, whole territory at once)" : \
           n eq "cem-central" ? "CEM: current at the innervation zone (propagating)" : \
           n eq "cem-instantaneous" ? "CEM: current at all nodes at once" : n
set multiplot layout 3,1 title "Masseters (jaw, both sides): bite force, fibre-resolved vs homogenised"
set xlabel "time [s]"
set ylabel "bite force |F| [N]"
plot for [i=1:words(runs)] in using 1:(column(i+1)) skip 1 with lines lw (6 - 1.5 * i) title (name_of(word(runs, i)))
# Each run over its own peak: time to force (0.5) and EMD (0.01) are read off these curves.
array peak[words(runs)]
do for [i=1:words(runs)] {
  stats in using (column(i+1)) skip 1 nooutput
  peak[i] = STATS_max > 0 ? STATS_max : 1
}
set title "each run over its own peak: the rise (time to force at 0.5, EMD at 0.01 of it)"
set xrange [0.05:0.25]
set yrange [0:1.05]
set ylabel "|F| / peak |F|"
set arrow 1 from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 2 lc rgb "#888888"
plot for [i=1:words(runs)] in using 1:(column(i+1) / peak[i]) skip 1 with linespoints lw (6 - 1.5 * i) pt 7 ps 0.5 \
     title (name_of(word(runs, i)))
set title "each run over its own peak: the relaxation (the drive falls from 0.35 s to 0 at 0.6 s)"
set key top right
set xrange [0.33:*]
plot for [i=1:words(runs)] in using 1:(column(i+1) / peak[i]) skip 1 with linespoints lw (6 - 1.5 * i) pt 7 ps 0.5 \
     title (name_of(word(runs, i)))
unset multiplot
