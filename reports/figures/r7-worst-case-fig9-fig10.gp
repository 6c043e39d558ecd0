# Fig. 9 and Fig. 10 recomputed (s = 1.73 nu): B, C1, C0; points: Table 1 as printed
set title 'Fig. 9 and Fig. 10 recomputed (s = 1.73 nu): B, C1, C0; points: Table 1 as printed' noenhanced
set xlabel 'kr / nu^2' noenhanced
set ylabel 'coefficient' noenhanced
set grid
set key outside right top noenhanced
set format y '%.7g'
set terminal pngcairo size 960,600 font 'sans,10'
set output 'r7-worst-case-fig9-fig10.png'
plot 'r7-worst-case-fig9-fig10.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'B (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'B (Table 1)', \
     'r7-worst-case-fig9-fig10.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'C1 (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'C1 (Table 1)', \
     'r7-worst-case-fig9-fig10.dat' index 4 using 1:2 with lines lw 1.5 lc 5 dt 1 title 'C0 (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'C0 (Table 1)'
unset output
set terminal svg size 960,600 dynamic font 'sans,10'
set output 'r7-worst-case-fig9-fig10.svg'
plot 'r7-worst-case-fig9-fig10.dat' index 0 using 1:2 with lines lw 1.5 lc 1 dt 1 title 'B (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 1 using 1:2 with linespoints pt 2 ps 1.0 lc 2 dt 1 title 'B (Table 1)', \
     'r7-worst-case-fig9-fig10.dat' index 2 using 1:2 with lines lw 1.5 lc 3 dt 1 title 'C1 (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 3 using 1:2 with linespoints pt 4 ps 1.0 lc 4 dt 1 title 'C1 (Table 1)', \
     'r7-worst-case-fig9-fig10.dat' index 4 using 1:2 with lines lw 1.5 lc 5 dt 1 title 'C0 (formulas)', \
     'r7-worst-case-fig9-fig10.dat' index 5 using 1:2 with linespoints pt 6 ps 1.0 lc 6 dt 1 title 'C0 (Table 1)'
unset output
