# Merkin §4: Q_x / Q'_x against latitude (v_E = 0, v_N const)
set title 'Merkin §4: Q_x / Q''_x against latitude (v_E = 0, v_N const)' noenhanced
set xlabel 'latitude [deg]' noenhanced
set ylabel 'Q_x / Q''_x' noenhanced
set grid
set key outside right top noenhanced
set format y '%.7g'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'm4-force-ratio-ratio.png'
plot 'm4-force-ratio-ratio.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'v_N = 5 m/s', \
     'm4-force-ratio-ratio.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'v_N = 10 m/s', \
     'm4-force-ratio-ratio.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'v_N = 25 m/s'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'm4-force-ratio-ratio.svg'
plot 'm4-force-ratio-ratio.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'v_N = 5 m/s', \
     'm4-force-ratio-ratio.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'v_N = 10 m/s', \
     'm4-force-ratio-ratio.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'v_N = 25 m/s'
unset output
