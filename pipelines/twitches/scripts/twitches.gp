# SPDX-License-Identifier: GPL-3.0-or-later
# Twitches of the 50-unit pool after one discharge at t = 0: alpha_i(t) (left) and the twitch force
# alpha_i IR_i at Eq. 9's nominal sizes, relative to unit 1's peak (right, log scale); calibrated
# amplitudes solid, every rate times one scaling (uniform) dashed for units 1 and 50.
set terminal pngcairo size 1400,600 font ",12"
set output out
set datafile separator ","
set multiplot layout 1,2
n = 50
ir(i) = 8.0 * (53.0 / 8.0) ** ((i - 1.0) / (n - 1.0))
set xrange [0:600]
set xlabel "time after the discharge [ms]"
set key top right
set grid
set ylabel "alpha_i = A2 / A2max (Eq. 15)"
set title "Twitch activity, all 50 units (grey), units 1, 10, 25, 50 coloured"
plot for [i=2:49] cal every ::1 using ($1*1000):(column(i+1)) with lines lc rgb "#cccccc" notitle, \
     cal every ::1 using ($1*1000):2 with lines lw 3 lc rgb "#1f77b4" title "unit 1 (123 ms)", \
     cal every ::1 using ($1*1000):11 with lines lw 2 lc rgb "#2ca02c" title "unit 10", \
     cal every ::1 using ($1*1000):26 with lines lw 2 lc rgb "#ff7f0e" title "unit 25", \
     cal every ::1 using ($1*1000):51 with lines lw 3 lc rgb "#d62728" title "unit 50 (41 ms)", \
     uni every ::1 using ($1*1000):2 with lines lw 2 dt 2 lc rgb "#1f77b4" title "unit 1, uniform (the same)", \
     uni every ::1 using ($1*1000):51 with lines lw 2 dt 2 lc rgb "#d62728" title "unit 50, uniform"
# Unit 1's peak, for the force scale.
stats cal every ::1 using 2 nooutput name "U1"
stats uni every ::1 using 2 nooutput name "V1"
set logscale y
set yrange [0.1:400]
set ylabel "twitch force alpha_i IR_i / unit 1's peak"
set title "Twitch force at nominal sizes 8 -> 53 fibres (method: 35x)"
plot for [i=2:49] cal every ::1 using ($1*1000):(column(i+1) * ir(i) / (U1_max * ir(1))) with lines lc rgb "#cccccc" notitle, \
     cal every ::1 using ($1*1000):($2 / U1_max) with lines lw 3 lc rgb "#1f77b4" title "unit 1", \
     cal every ::1 using ($1*1000):($11 * ir(10) / (U1_max * ir(1))) with lines lw 2 lc rgb "#2ca02c" title "unit 10", \
     cal every ::1 using ($1*1000):($26 * ir(25) / (U1_max * ir(1))) with lines lw 2 lc rgb "#ff7f0e" title "unit 25", \
     cal every ::1 using ($1*1000):($51 * ir(50) / (U1_max * ir(1))) with lines lw 3 lc rgb "#d62728" title "unit 50", \
     uni every ::1 using ($1*1000):($51 * ir(50) / (V1_max * ir(1))) with lines lw 2 dt 2 lc rgb "#d62728" title "unit 50, uniform", \
     35 with lines lw 1 dt 3 lc rgb "black" title "35"
unset multiplot
