# r2-nutation: approximation error against the small parameter
set title 'r2-nutation: approximation error against the small parameter' noenhanced
set xlabel 'small parameter' noenhanced
set ylabel 'relative error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r2-nutation-claims.png'
plot 'r2-nutation-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'pendulum-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'gyros-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'pendulum-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'gyros-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'springs-2.13 (order 0.00)', \
     'r2-nutation-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'angular-velocity-2.5 (order 1.99)', \
     'r2-nutation-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'angular-velocity-2.5-z (order 1.00)', \
     'r2-nutation-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'momentum-2.6 (order 2.00)', \
     'r2-nutation-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'moment-2.8 (order 2.00)', \
     'r2-nutation-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'moments-2.10 (order 1.99)', \
     'r2-nutation-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'moments-2.3 (order 2.00)', \
     'r2-nutation-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'multibody-2.11 (order 1.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r2-nutation-claims.svg'
plot 'r2-nutation-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'pendulum-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'gyros-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'pendulum-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'gyros-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'springs-2.13 (order 0.00)', \
     'r2-nutation-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'angular-velocity-2.5 (order 1.99)', \
     'r2-nutation-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'angular-velocity-2.5-z (order 1.00)', \
     'r2-nutation-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'momentum-2.6 (order 2.00)', \
     'r2-nutation-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'moment-2.8 (order 2.00)', \
     'r2-nutation-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'moments-2.10 (order 1.99)', \
     'r2-nutation-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'moments-2.3 (order 2.00)', \
     'r2-nutation-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'multibody-2.11 (order 1.00)'
unset output
