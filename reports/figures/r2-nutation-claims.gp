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
     'r2-nutation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'springs-2.13 (order 0.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r2-nutation-claims.svg'
plot 'r2-nutation-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'pendulum-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'gyros-limit (order 1.00)', \
     'r2-nutation-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'pendulum-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'gyros-limit-slow-start (order 1.00)', \
     'r2-nutation-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'springs-2.13 (order 0.00)'
unset output
