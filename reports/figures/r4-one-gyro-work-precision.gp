# r4-one-gyro: work against precision
set title 'r4-one-gyro: work against precision' noenhanced
set xlabel 'RHS evaluations' noenhanced
set ylabel 'rel linf error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r4-one-gyro-work-precision.png'
plot 'r4-one-gyro-work-precision.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'rk4', \
     'r4-one-gyro-work-precision.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'adams_bashforth_moulton', \
     'r4-one-gyro-work-precision.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'dopri5', \
     'r4-one-gyro-work-precision.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'cash_karp54', \
     'r4-one-gyro-work-precision.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'fehlberg78', \
     'r4-one-gyro-work-precision.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'bulirsch_stoer', \
     'r4-one-gyro-work-precision.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'rosenbrock4', \
     'r4-one-gyro-work-precision.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'cvode_adams', \
     'r4-one-gyro-work-precision.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'cvode_bdf'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r4-one-gyro-work-precision.svg'
plot 'r4-one-gyro-work-precision.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'rk4', \
     'r4-one-gyro-work-precision.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'adams_bashforth_moulton', \
     'r4-one-gyro-work-precision.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'dopri5', \
     'r4-one-gyro-work-precision.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'cash_karp54', \
     'r4-one-gyro-work-precision.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'fehlberg78', \
     'r4-one-gyro-work-precision.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'bulirsch_stoer', \
     'r4-one-gyro-work-precision.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'rosenbrock4', \
     'r4-one-gyro-work-precision.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'cvode_adams', \
     'r4-one-gyro-work-precision.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'cvode_bdf'
unset output
