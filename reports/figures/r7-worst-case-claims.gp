# r7-worst-case: approximation error against the small parameter
set title 'r7-worst-case: approximation error against the small parameter' noenhanced
set xlabel 'small parameter' noenhanced
set ylabel 'relative error' noenhanced
set grid
set key outside right top noenhanced
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r7-worst-case-claims.png'
plot 'r7-worst-case-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'finite-duration-8.1 (order 1.00)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r7-worst-case-claims.svg'
plot 'r7-worst-case-claims.dat' index 0 using 1:2 with linespoints pt 1 ps 1.0 lc 1 dt 1 title 'finite-duration-8.1 (order 1.00)'
unset output
