# Deflection of gravity from attraction against latitude (Merkin ellipsoid)
set title 'Deflection of gravity from attraction against latitude (Merkin ellipsoid)' noenhanced
set xlabel 'latitude [deg]' noenhanced
set ylabel 'nu [arcmin]' noenhanced
set grid
set key outside right top noenhanced
set format y '%.7g'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'm1-deflection-deflection.png'
plot 'm1-deflection-deflection.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title '(1.6), first order', \
     'm1-deflection-deflection.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'exact: atan2(U^2 R1 sin phi cos phi, g + U^2 R1 cos^2 phi)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'm1-deflection-deflection.svg'
plot 'm1-deflection-deflection.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title '(1.6), first order', \
     'm1-deflection-deflection.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'exact: atan2(U^2 R1 sin phi cos phi, g + U^2 R1 cos^2 phi)'
unset output
