set terminal svg size 800,560 dynamic noenhanced
set output 'stress_strain.svg'
set datafile separator ','
set key outside right
set grid
set xlabel 'eps_y [1e-3]'
set ylabel 'sigma_y/E0 [1e-3]'
set title 'Fig. 3.23: stress-strain curves, realization 0, 85x243 unless labelled'
plot 'curve_low41_1.csv' using ($2*1e3):($4*1e3) with lines lw 2 title '1 /s (41x121)', \
  'curve_low41_1e1.csv' using ($2*1e3):($4*1e3) with lines lw 2 title '1e1 /s (41x121)', \
  'curve_1e1.csv' using ($2*1e3):($4*1e3) with lines title '1e1 /s', \
  'curve_1e2.csv' using ($2*1e3):($4*1e3) with lines title '1e2 /s', \
  'curve_1e3.csv' using ($2*1e3):($4*1e3) with lines title '1e3 /s', \
  'curve_1e4.csv' using ($2*1e3):($4*1e3) with lines title '1e4 /s', \
  'curve_1e5.csv' using ($2*1e3):($4*1e3) with lines title '1e5 /s', \
  'curve_1e6.csv' using ($2*1e3):($4*1e3) with lines title '1e6 /s', \
  'curve_3e6.csv' using ($2*1e3):($4*1e3) with lines title '3e6 /s', \
  'curve_1e7.csv' using ($2*1e3):($4*1e3) with lines title '1e7 /s', \
  'curve_3e7.csv' using ($2*1e3):($4*1e3) with lines title '3e7 /s', \
  'curve_1e8.csv' using ($2*1e3):($4*1e3) with lines title '1e8 /s', \
  'curve_static_r0.csv' using ($2*1e3):($4*1e3) with lines dt 2 lw 2 title 'quasi-static (59x143)'
