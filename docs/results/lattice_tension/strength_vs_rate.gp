set terminal svg size 800,560 dynamic noenhanced
set output 'strength_vs_rate.svg'
set datafile separator ','
set key outside right
set grid
set logscale xy
set format x '1e%T'
set xlabel 'strain rate [1/s]'
set ylabel 'sigma_m/E0'
set title 'Fig. 3.26: dynamic strength vs rate (zeta = 0.052)'
f(x) = 10**(-3.46290898831645) * x**(0.052391913999740414)
g(x) = 10**(-3.0316433700839185) * x**(0.013617117591034858)
set xrange [0.5:3e8]
$book << EOD
1,0.0649e-3
10,0.0887e-3
1e3,0.235e-3
1e5,0.482e-3
1e7,1.07e-3
EOD
plot 'strength_vs_rate_curves.csv' using 1:2 w p pt 7 title 'realization 0', '../strength_vs_rate.csv' using (strcol(7) eq 'dynamic' && strcol(8) eq '85x243' ? $1 : 1/0):3:5:6 with yerrorbars title 'mean, min-max (85x243)', '../strength_vs_rate.csv' using (strcol(7) eq 'dynamic' && strcol(8) eq '41x121' ? $1 : 1/0):3 w p pt 6 ps 1.5 title 'dynamic 41x121', $book using 1:2 w p pt 4 ps 1.5 title 'book Table 3.1', '../strength_vs_rate.csv' using ($1==0?1:1/0):3 w p pt 9 ps 1.5 title 'quasi-static', (x<1000000.0? f(x) : 1/0) title 'fit, rising branch', (x>=100000.0? g(x):1/0) title 'fit, plateau'
