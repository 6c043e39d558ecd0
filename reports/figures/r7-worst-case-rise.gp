# Worst-case manoeuvre: |W| after N reversals over W_m(inf)
set title 'Worst-case manoeuvre: |W| after N reversals over W_m(inf)' noenhanced
set xlabel 'reversals N' noenhanced
set ylabel '|W| / W_m(inf)' noenhanced
set grid
set key outside right top noenhanced
set format y '%.7g'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r7-worst-case-rise.png'
plot 'r7-worst-case-rise.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title '1 - D^N', \
     'r7-worst-case-rise.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'expm on (7.7)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r7-worst-case-rise.svg'
plot 'r7-worst-case-rise.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title '1 - D^N', \
     'r7-worst-case-rise.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'expm on (7.7)'
unset output
