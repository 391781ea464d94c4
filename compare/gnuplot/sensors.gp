# sensors.png: a dam break's pressure on the far wall, p/(rho g H) against
# t (g/H)^(1/2), one panel per sensor: the experiment (for a sensor with
# repeated measurements its median and 2.5-97.5 % band) and each solver.
#
#   cd figures && gnuplot -c sensors.gp sensors.par
#
# data/sensor<N>_experiment.dat: t, median [, 2.5 %, 97.5 %];
# data/sensor<N>_<solver>.dat: t, p/(rho g H).
# sensors.par: fig_title, t_max, the sensors: sensor_stem_n, and for each
# sensor_stem (sensor<N>), sensor_t (title), sensor_band (1: a band); and
# the solvers: solver_id_n, and for each solver_id, solver_lc, solver_t.
if (ARGC < 1) { print "usage: gnuplot -c sensors.gp sensors.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1400,1000 font 'Sans,11'
set output 'sensors.png'
set multiplot layout 2,2 title fig_title.': pressure on the far wall'
set grid
set key top right
set datafile missing 'NaN'
set xlabel 't (g / H)^{1/2}'
set ylabel 'p / (rho g H)'
set xrange [0:t_max]
set yrange [-0.2:*]
experiment(i) = 'data/'.sensor_stem[i].'_experiment.dat'
run(i, k) = 'data/'.sensor_stem[i].'_'.solver_id[k].'.dat'
do for [i=1:sensor_stem_n] {
  set title sensor_t[i]
  if (sensor_band[i]) {
    plot experiment(i) u 1:3:4 w filledcurves fc rgb '#bbbbbb' fs solid 0.6 noborder t 'experiment, 2.5-97.5 %', \
         '' u 1:2 w l lw 1.5 lc rgb '#000000' t 'experiment, median', \
         for [k=1:solver_id_n] run(i, k) u 1:2 w l lw 1.5 lc rgb solver_lc[k] t solver_t[k]
  } else {
    plot experiment(i) u 1:2 w lp lw 1.5 pt 7 ps 0.5 lc rgb '#000000' t 'experiment (digitised)', \
         for [k=1:solver_id_n] run(i, k) u 1:2 w l lw 1.5 lc rgb solver_lc[k] t solver_t[k]
  }
}
unset multiplot
