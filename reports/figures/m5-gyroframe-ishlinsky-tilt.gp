# Ishlinsky's frame on the ellipsoid: equilibrium tilt against the deflection nu
set title 'Ishlinsky''s frame on the ellipsoid: equilibrium tilt against the deflection nu' noenhanced
set xlabel 'latitude [deg]' noenhanced
set ylabel 'angle [arcmin]' noenhanced
set grid
set key outside right top noenhanced
set format y '%.7g'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'm5-gyroframe-ishlinsky-tilt.png'
plot 'm5-gyroframe-ishlinsky-tilt.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'frame tilt, (5.1) with (5.4), stationary', \
     'm5-gyroframe-ishlinsky-tilt.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'nu, exact', \
     'm5-gyroframe-ishlinsky-tilt.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'nu, (1.6)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'm5-gyroframe-ishlinsky-tilt.svg'
plot 'm5-gyroframe-ishlinsky-tilt.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'frame tilt, (5.1) with (5.4), stationary', \
     'm5-gyroframe-ishlinsky-tilt.dat' index 1 using 1:2 with lines lw 1.5 lc 2 dt 1 title 'nu, exact', \
     'm5-gyroframe-ishlinsky-tilt.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'nu, (1.6)'
unset output
