# r5-fast-circulation: approximation error against the small parameter
set title 'r5-fast-circulation: approximation error against the small parameter' noenhanced
set xlabel 'small parameter' noenhanced
set ylabel 'relative error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r5-fast-circulation-claims.png'
plot 'r5-fast-circulation-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'pendulum-1-circ (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'gyro-1-circ (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'pendulum-4-circ (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'gyro-4-circ (order 1.98)', \
     'r5-fast-circulation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'pendulum-modulus (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'gyro-modulus (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'pendulum-vanishes (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'pendulum-max-ratio (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'same-course-pendulum (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'same-course-gyro (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'reversal-state-pendulum (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'reversal-state-gyro (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 12 using 1:2 with linespoints pt 1 ps 1.0 lc 5 dt 2 title 'reversal-beta-max (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 13 using 1:2 with linespoints pt 2 ps 1.0 lc 6 dt 2 title 'max-at-180 (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 14 using 1:2 with linespoints pt 3 ps 1.0 lc 7 dt 2 title 'max-at-180-pendulum (order -0.03)', \
     'r5-fast-circulation-claims.dat' index 15 using 1:2 with linespoints pt 4 ps 1.0 lc 8 dt 2 title 'max-quarter-period (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 16 using 1:2 with linespoints pt 5 ps 1.0 lc 1 dt 3 title 'law-5.33-beta (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 17 using 1:2 with linespoints pt 6 ps 1.0 lc 2 dt 3 title 'law-5.33-gamma (order 1.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r5-fast-circulation-claims.svg'
plot 'r5-fast-circulation-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'pendulum-1-circ (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'gyro-1-circ (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'pendulum-4-circ (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'gyro-4-circ (order 1.98)', \
     'r5-fast-circulation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'pendulum-modulus (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'gyro-modulus (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'pendulum-vanishes (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'pendulum-max-ratio (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'same-course-pendulum (order 0.00)', \
     'r5-fast-circulation-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'same-course-gyro (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'reversal-state-pendulum (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'reversal-state-gyro (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 12 using 1:2 with linespoints pt 1 ps 1.0 lc 5 dt 2 title 'reversal-beta-max (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 13 using 1:2 with linespoints pt 2 ps 1.0 lc 6 dt 2 title 'max-at-180 (order 2.00)', \
     'r5-fast-circulation-claims.dat' index 14 using 1:2 with linespoints pt 3 ps 1.0 lc 7 dt 2 title 'max-at-180-pendulum (order -0.03)', \
     'r5-fast-circulation-claims.dat' index 15 using 1:2 with linespoints pt 4 ps 1.0 lc 8 dt 2 title 'max-quarter-period (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 16 using 1:2 with linespoints pt 5 ps 1.0 lc 1 dt 3 title 'law-5.33-beta (order 1.00)', \
     'r5-fast-circulation-claims.dat' index 17 using 1:2 with linespoints pt 6 ps 1.0 lc 2 dt 3 title 'law-5.33-gamma (order 1.00)'
unset output
