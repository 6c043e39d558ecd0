# m3-first-order: approximation error against the small parameter
set title 'm3-first-order: approximation error against the small parameter' noenhanced
set xlabel 'small parameter' noenhanced
set ylabel 'relative error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'm3-first-order-claims.png'
plot 'm3-first-order-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'R1/R2 (order 2.00)', \
     'm3-first-order-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'mu-dot (order 1.00)', \
     'm3-first-order-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'tan-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'sin-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'cos-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'V-x (order 2.00)', \
     'm3-first-order-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'V-y (order 1.00)', \
     'm3-first-order-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'omega1 (order 2.00)', \
     'm3-first-order-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'omega (order 2.00)', \
     'm3-first-order-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'w-zeta (order 2.00)', \
     'm3-first-order-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'w-x (order 2.00)', \
     'm3-first-order-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'w-y (order 2.00)', \
     'm3-first-order-claims.dat' index 12 using 1:2 with linespoints pt 1 ps 1.0 lc 5 dt 2 title 'w-x-3.9 (order 1.00)', \
     'm3-first-order-claims.dat' index 13 using 1:2 with linespoints pt 2 ps 1.0 lc 6 dt 2 title 'w-y-3.9 (order 1.00)', \
     'm3-first-order-claims.dat' index 14 using 1:2 with linespoints pt 3 ps 1.0 lc 7 dt 2 title 'w-z-3.9 (order 1.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'm3-first-order-claims.svg'
plot 'm3-first-order-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'R1/R2 (order 2.00)', \
     'm3-first-order-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'mu-dot (order 1.00)', \
     'm3-first-order-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'tan-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'sin-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'cos-theta (order 2.00)', \
     'm3-first-order-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'V-x (order 2.00)', \
     'm3-first-order-claims.dat' index 6 using 1:2 with linespoints pt 7 ps 1.0 lc 7 dt 1 title 'V-y (order 1.00)', \
     'm3-first-order-claims.dat' index 7 using 1:2 with linespoints pt 8 ps 1.0 lc 8 dt 1 title 'omega1 (order 2.00)', \
     'm3-first-order-claims.dat' index 8 using 1:2 with linespoints pt 9 ps 1.0 lc 1 dt 2 title 'omega (order 2.00)', \
     'm3-first-order-claims.dat' index 9 using 1:2 with linespoints pt 10 ps 1.0 lc 2 dt 2 title 'w-zeta (order 2.00)', \
     'm3-first-order-claims.dat' index 10 using 1:2 with linespoints pt 11 ps 1.0 lc 3 dt 2 title 'w-x (order 2.00)', \
     'm3-first-order-claims.dat' index 11 using 1:2 with linespoints pt 12 ps 1.0 lc 4 dt 2 title 'w-y (order 2.00)', \
     'm3-first-order-claims.dat' index 12 using 1:2 with linespoints pt 1 ps 1.0 lc 5 dt 2 title 'w-x-3.9 (order 1.00)', \
     'm3-first-order-claims.dat' index 13 using 1:2 with linespoints pt 2 ps 1.0 lc 6 dt 2 title 'w-y-3.9 (order 1.00)', \
     'm3-first-order-claims.dat' index 14 using 1:2 with linespoints pt 3 ps 1.0 lc 7 dt 2 title 'w-z-3.9 (order 1.00)'
unset output
