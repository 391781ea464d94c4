# residual_height.png: a dam break's column height at the back wall, h/H
# against tau = t (g/a)^(1/2): Martin & Moyce's measurements and each solver.
#
#   cd figures && gnuplot -c residual_height.gp residual_height.par
#
# residual_height.par: fig_title, and the solvers' curves: curve_n, and for
# each curve_file (data/residual_<solver>.dat: tau, h/H), curve_lc, curve_t.
if (ARGC < 1) { print "usage: gnuplot -c residual_height.gp residual_height.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,800 font 'Sans,11'
set output 'residual_height.png'
set title fig_title.': the height of the column at the back wall'
set grid
set key top right
set datafile missing 'NaN'
set xlabel 'tau = t (g / a)^{1/2}'
set ylabel 'h / H'
set xrange [0:*]
set yrange [0:1.1]
plot 'data/residual_martin_moyce.dat' u 1:2 w p pt 5 ps 1.3 lc rgb '#000000' t 'Martin and Moyce (1952)', \
     for [k=1:curve_n] curve_file[k] u 1:2 w l lw 2 lc rgb curve_lc[k] t curve_t[k]
