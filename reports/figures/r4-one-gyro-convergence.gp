# r4-one-gyro: fixed-step convergence
set title 'r4-one-gyro: fixed-step convergence' noenhanced
set xlabel 'dt [s]' noenhanced
set ylabel 'rel linf error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r4-one-gyro-convergence.png'
plot 'r4-one-gyro-convergence.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'rk4 (order 4.00)', \
     'r4-one-gyro-convergence.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'adams_bashforth_moulton (order 4.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r4-one-gyro-convergence.svg'
plot 'r4-one-gyro-convergence.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'rk4 (order 4.00)', \
     'r4-one-gyro-convergence.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'adams_bashforth_moulton (order 4.00)'
unset output
