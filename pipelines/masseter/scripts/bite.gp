# SPDX-License-Identifier: GPL-3.0-or-later
# The method's Fig. 6: bite force magnitude, horizontal angle and angle to the vertical plane over
# time, every distribution (thin, coloured) and the spatially constant status quo (thick black),
# from scripts/bite_direction.py's traces (angles blank where |F| is below the study's fraction
# of the run's peak, where the direction means nothing).
set terminal pngcairo size 1100,1100 font ",11"
set output out
set datafile separator ","
set datafile columnheaders
set datafile missing "NA"
set multiplot layout 3,1 title "Bite force at the right molar over the ramp-hold-ramp drive (method: Fig. 6)"
set key outside right
set grid
set xlabel "time [s]"
sel(r, c) = strcol("run") eq r ? column(c) : NaN
# One clearly distinct colour per distribution (Okabe-Ito and Tableau), cycled beyond ten.
colours = "#E69F00 #56B4E9 #009E73 #D55E00 #CC79A7 #0072B2 #8C564B #BCBD22 #7F7F7F #F0E442"
col(i) = word(colours, (i - 1) % words(colours) + 1)
nd = words(dists)
set ylabel "bite force |F| [N]"
plot for [i=1:nd] in using "time_s":(sel(word(dists, i), "magnitude_N")) with lines lw 2 lc rgb col(i) title "distribution ".word(dists, i), \
     in using "time_s":(sel("const", "magnitude_N")) with lines lw 4 lc rgb "black" title "status quo"
# F_PA = 0 at -90 and +90 deg: between the two the force has an anterior part, beyond them a
# posterior one. Each line is drawn only when the angles cross it (an arrow outside the plotted
# range would be drawn on the wrong panel).
set ylabel "horizontal angle [deg]\n(0 anterior, +90 right, -90 left, +-180 posterior)"
stats in using "horizontal_angle_deg" nooutput
if (STATS_min < -90 && STATS_max > -90) {
  set arrow 1 from graph 0, first -90 to graph 1, first -90 nohead dt 2 lc rgb "#888888"
  set label 1 "F_{PA} = 0: anterior above, posterior below" at graph 0.01, first -90 offset 0,0.7 tc rgb "#666666" font ",9"
}
if (STATS_min < 90 && STATS_max > 90) {
  set arrow 2 from graph 0, first 90 to graph 1, first 90 nohead dt 2 lc rgb "#888888"
  set label 2 "F_{PA} = 0: anterior below, posterior above" at graph 0.01, first 90 offset 0,-0.7 tc rgb "#666666" font ",9"
}
plot for [i=1:nd] in using "time_s":(sel(word(dists, i), "horizontal_angle_deg")) with lines lw 2 lc rgb col(i) title "distribution ".word(dists, i), \
     in using "time_s":(sel("const", "horizontal_angle_deg")) with lines lw 4 lc rgb "black" title "status quo"
unset arrow 1; unset label 1; unset arrow 2; unset label 2
set ylabel "angle to the vertical midsagittal plane [deg]\n(+ towards the left)"
plot for [i=1:nd] in using "time_s":(sel(word(dists, i), "vertical_plane_angle_deg")) with lines lw 2 lc rgb col(i) title "distribution ".word(dists, i), \
     in using "time_s":(sel("const", "vertical_plane_angle_deg")) with lines lw 4 lc rgb "black" title "status quo"
unset multiplot
