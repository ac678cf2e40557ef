set terminal pngcairo size 1000,700 noenhanced
set datafile separator ','
set key top right
set xlabel 'delta a / l_c'
set ylabel 'sigma_r^c / K0'
set grid
set output 'traction_high.png'
set title 'Fig. 3.37a: radial traction at the rim, mean +- std'
plot 'rate_0.135/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#1f77b4' notitle, 'rate_0.08/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#d62728' notitle, 'rate_0.04/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#2ca02c' notitle, 'rate_0.135/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'adot = 0.135 C_L', 'rate_0.08/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#d62728' title 'adot = 0.08 C_L', 'rate_0.04/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#2ca02c' title 'adot = 0.04 C_L', 0.24300000000000002 with lines dt 2 lc 'gray' title '(3.6) rho C_L adot at 0.135', 0.14400000000000002 with lines dt 2 lc 'gray' title '(3.6) rho C_L adot at 0.08', 0.07200000000000001 with lines dt 2 lc 'gray' title '(3.6) rho C_L adot at 0.04'
set output 'traction_low.png'
set title 'Fig. 3.37b: radial traction at the rim (absorbing boundary), mean +- std'
plot 'rate_0.022/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#9467bd' notitle, 'rate_0.0135/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#ff7f0e' notitle, 'rate_0.007/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#17becf' notitle, 'rate_0.00135/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '#000000' notitle, 'rate_0.022/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#9467bd' title 'adot = 0.022 C_L', 'rate_0.0135/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#ff7f0e' title 'adot = 0.0135 C_L', 'rate_0.007/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#17becf' title 'adot = 0.007 C_L', 'rate_0.00135/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#000000' title 'adot = 0.00135 C_L', 0.0086 with lines dt 2 lw 2 lc 'black' title '(3.8) static value 0.0086 K0'
set output 'traction_rim_laws.png'
set title 'rim laws: kinematic (solid) and wall (dashed), mean of 10 realizations'
plot 'rate_0.135/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'kinematic 0.135 C_L', 'rate_0.08/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#d62728' title 'kinematic 0.08 C_L', 'rate_0.04/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 1 lc rgb '#2ca02c' title 'kinematic 0.04 C_L', 'wall_0.135/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'wall 0.135 C_L', 'wall_0.08/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 2 lc rgb '#d62728' title 'wall 0.08 C_L', 'wall_0.04/traction_mean.csv' every ::1 using 2:3 with lines lw 2 dt 2 lc rgb '#2ca02c' title 'wall 0.04 C_L'
set datafile separator whitespace
set output 'damage_regions.png'
set title 'Fig. 3.36: broken-link fraction n/N per region, adot = 0.135 C_L'
set ylabel 'n/N'
plot 'damage_regions_0.135.dat' index 0 using 1:2 with lines lw 2 title 'region A', 'damage_regions_0.135.dat' index 1 using 1:2 with lines lw 2 title 'region B', 'damage_regions_0.135.dat' index 2 using 1:2 with lines lw 2 title 'region C', 'damage_regions_0.135.dat' index 3 using 1:2 with lines lw 2 title 'region D', 'damage_regions_0.135.dat' index 4 using 1:2 with lines lw 2 title 'region E'
set output 'energies_0.135.png'
set title 'Fig. 3.33: energies in the regions, adot = 0.135 C_L'
set xlabel 'time (reduced)'
set ylabel 'energy (reduced)'
plot 'energies_0.135.dat' using 1:6 with lines lw 2 title 'total K+P+D', '' using 1:3 with lines lw 2 title 'kinetic K', '' using 1:4 with lines lw 2 title 'potential P', '' using 1:5 with lines lw 2 title 'rupture D'
set output 'energies_0.00135.png'
set title 'Fig. 3.33: energies in the regions, adot = 0.00135 C_L'
set xlabel 'time (reduced)'
set ylabel 'energy (reduced)'
plot 'energies_0.00135.dat' using 1:6 with lines lw 2 title 'total K+P+D', '' using 1:3 with lines lw 2 title 'kinetic K', '' using 1:4 with lines lw 2 title 'potential P', '' using 1:5 with lines lw 2 title 'rupture D'
set terminal pngcairo size 1600,450 noenhanced
set output 'damage_patterns.png'
unset grid
set multiplot layout 1,4 title 'Fig. 3.31: broken links at the end of the run (realization 0)'
set size ratio -1
unset key
unset xlabel
unset ylabel
set title 'adot = 0.135 C_L'
plot 'rate_0.135/damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'
set title 'adot = 0.04 C_L'
plot 'rate_0.04/damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'
set title 'adot = 0.0135 C_L'
plot 'rate_0.0135/damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'
set title 'adot = 0.00135 C_L'
plot 'rate_0.00135/damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'
unset multiplot
