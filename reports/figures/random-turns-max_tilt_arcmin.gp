# random-turns: largest tilt [arcmin], the largest over each point's samples
set title 'random-turns: largest tilt [arcmin], the largest over each point''s samples' noenhanced
set xlabel 's, 1/s' noenhanced
set ylabel 'free_period_min, min' noenhanced
set cblabel 'largest tilt [arcmin]' noenhanced
set palette defined (0 '#440154', 1 '#472c7a', 2 '#3b518b', 3 '#2c718e', 4 '#21908d', 5 '#27ad81', 6 '#5cc863', 7 '#aadc32', 8 '#fde725')
set tics out
set xrange [0.0007333333333:0.04126666667]
set yrange [1.666666667:12.33333333]
set terminal pngcairo size 960,720 font 'sans,10'
set output 'random-turns-max_tilt_arcmin.png'
plot 'random-turns-max_tilt_arcmin.dat' using 1:2:3 with image notitle
unset output
set terminal svg size 960,720 dynamic font 'sans,10'
set output 'random-turns-max_tilt_arcmin.svg'
plot 'random-turns-max_tilt_arcmin.dat' using 1:2:3 with image notitle
unset output
