# Schuler tuning: pendulum deviation along a random manoeuvre (expm)
set title 'Schuler tuning: pendulum deviation along a random manoeuvre (expm)' noenhanced
set xlabel 't [s]' noenhanced
set ylabel '|w| = |alpha + i beta| [rad]' noenhanced
set grid
set key outside right top noenhanced
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r6-schuler-invariant.png'
plot 'r6-schuler-invariant.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'kr = g/R (tuned)', \
     'r6-schuler-invariant.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'kr = 1.2 g/R (detuned)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r6-schuler-invariant.svg'
plot 'r6-schuler-invariant.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'kr = g/R (tuned)', \
     'r6-schuler-invariant.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'kr = 1.2 g/R (detuned)'
unset output
