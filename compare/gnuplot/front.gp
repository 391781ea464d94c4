# front.png: a dam break's surge front, Z = x/a against T = t (g H)^(1/2)/a:
# Ritter's shallow-water front, Martin & Moyce's and Koshizuka & Oka's
# measurements, and the time each solver's front passes each gauge.
#
#   cd figures && gnuplot -c front.gp front.par
#
# front.par: fig_title, z_max (the tank's length over the column's), and the
# solvers' curves: curve_n, and for each curve_file (data/front_<solver>.dat:
# T, Z), curve_lc (colour), curve_t (title).
if (ARGC < 1) { print "usage: gnuplot -c front.gp front.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,800 font 'Sans,11'
set output 'front.png'
set title fig_title.': the surge front'
set grid
set key top left
set datafile missing 'NaN'
set xlabel 'T = t (g H)^{1/2} / a'
set ylabel 'Z = x / a'
set xrange [0:*]
set yrange [1:z_max]
plot 1 + 2 * x w l dt 2 lc rgb '#888888' t 'Ritter (shallow water)', \
     'data/front_martin_moyce.dat' u 1:2 w p pt 5 ps 1.3 lc rgb '#000000' t 'Martin and Moyce (1952)', \
     'data/front_koshizuka_oka.dat' u 1:2 w p pt 6 ps 1.3 lc rgb '#2ca02c' t 'Koshizuka and Oka (1996)', \
     for [k=1:curve_n] curve_file[k] u 1:2 w lp lw 2 pt 7 ps 0.8 lc rgb curve_lc[k] t curve_t[k]
