# r4-one-gyro: error against time (verify settings)
set title 'r4-one-gyro: error against time (verify settings)' noenhanced
set xlabel 't [s]' noenhanced
set ylabel 'max |error| / state scale' noenhanced
set grid
set key outside right top noenhanced
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r4-one-gyro-error-time.png'
plot 'r4-one-gyro-error-time.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'rk4', \
     'r4-one-gyro-error-time.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'adams_bashforth_moulton', \
     'r4-one-gyro-error-time.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'dopri5', \
     'r4-one-gyro-error-time.dat' index 3 using 1:2 with lines lw 1.5 lc 4 dt 1 title 'cash_karp54', \
     'r4-one-gyro-error-time.dat' index 4 using 1:2 with lines lw 1.5 lc 5 dt 1 title 'fehlberg78', \
     'r4-one-gyro-error-time.dat' index 5 using 1:2 with lines lw 1.5 lc 6 dt 1 title 'bulirsch_stoer', \
     'r4-one-gyro-error-time.dat' index 6 using 1:2 with lines lw 1.5 lc 7 dt 1 title 'rosenbrock4', \
     'r4-one-gyro-error-time.dat' index 7 using 1:2 with lines lw 1.5 lc 8 dt 1 title 'expm', \
     'r4-one-gyro-error-time.dat' index 8 using 1:2 with lines lw 1.5 lc 1 dt 2 title 'cvode_adams', \
     'r4-one-gyro-error-time.dat' index 9 using 1:2 with lines lw 1.5 lc 2 dt 2 title 'cvode_bdf'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r4-one-gyro-error-time.svg'
plot 'r4-one-gyro-error-time.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'rk4', \
     'r4-one-gyro-error-time.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'adams_bashforth_moulton', \
     'r4-one-gyro-error-time.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'dopri5', \
     'r4-one-gyro-error-time.dat' index 3 using 1:2 with lines lw 1.5 lc 4 dt 1 title 'cash_karp54', \
     'r4-one-gyro-error-time.dat' index 4 using 1:2 with lines lw 1.5 lc 5 dt 1 title 'fehlberg78', \
     'r4-one-gyro-error-time.dat' index 5 using 1:2 with lines lw 1.5 lc 6 dt 1 title 'bulirsch_stoer', \
     'r4-one-gyro-error-time.dat' index 6 using 1:2 with lines lw 1.5 lc 7 dt 1 title 'rosenbrock4', \
     'r4-one-gyro-error-time.dat' index 7 using 1:2 with lines lw 1.5 lc 8 dt 1 title 'expm', \
     'r4-one-gyro-error-time.dat' index 8 using 1:2 with lines lw 1.5 lc 1 dt 2 title 'cvode_adams', \
     'r4-one-gyro-error-time.dat' index 9 using 1:2 with lines lw 1.5 lc 2 dt 2 title 'cvode_bdf'
unset output
