set terminal pngcairo size 1000,650 noenhanced
set datafile separator ','
set key top right
set grid
set xlabel 'delta a / l_c'
set ylabel 'sigma_r^c / K0'
set output 'traction.png'
set title 'Rim traction: brittle vs LAMMPS (lmp, exported deck), 21 x 25, adot = 0.135 C_L'
plot 'comparison.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder title 'brittle ensemble mean +- std', '' every ::1 using 2:3 with lines lw 1 lc 'gray' title 'brittle ensemble mean', '' every ::1 using 2:5 with lines lw 2 lc '#1f77b4' title 'brittle r0', '' every ::1 using 2:7 with points pt 6 ps 1.3 lc '#1f77b4' title 'LAMMPS r0 (1 rank)', '' every ::1 using 2:6 with lines lw 2 lc '#d62728' title 'brittle r1', '' every ::1 using 2:8 with points pt 6 ps 1.3 lc '#d62728' title 'LAMMPS r1 (1 rank)'
