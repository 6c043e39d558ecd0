# r5-short-acceleration: approximation error against the small parameter
set title 'r5-short-acceleration: approximation error against the small parameter' noenhanced
set xlabel 'small parameter' noenhanced
set ylabel 'relative error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r5-short-acceleration-claims.png'
plot 'r5-short-acceleration-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'end-gamma (order 1.07)', \
     'r5-short-acceleration-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'end-beta (order 0.22)', \
     'r5-short-acceleration-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'end-beta-s0 (order 0.99)', \
     'r5-short-acceleration-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'beta-max-s0 (order 2.00)', \
     'r5-short-acceleration-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'after-s0-beta (order 1.00)', \
     'r5-short-acceleration-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'after-s0-gamma (order 1.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r5-short-acceleration-claims.svg'
plot 'r5-short-acceleration-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'end-gamma (order 1.07)', \
     'r5-short-acceleration-claims.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'end-beta (order 0.22)', \
     'r5-short-acceleration-claims.dat' index 2 using 1:2 with linespoints pt 3 ps 1.0 lc 3 dt 1 title 'end-beta-s0 (order 0.99)', \
     'r5-short-acceleration-claims.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'beta-max-s0 (order 2.00)', \
     'r5-short-acceleration-claims.dat' index 4 using 1:2 with linespoints pt 5 ps 1.0 lc 5 dt 1 title 'after-s0-beta (order 1.00)', \
     'r5-short-acceleration-claims.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'after-s0-gamma (order 1.00)'
unset output
