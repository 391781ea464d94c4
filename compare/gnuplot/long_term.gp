# long_term.png: the long term against time, the solvers together: the wall
# force (with the bore theory's rho0 g h1^2/2), the run-up on the wall (and
# two particles or cells thick), and the water depth at the gauges (with
# the bore theory's h1) where there is a depth to show.
#
#   cd figures && gnuplot -c long_term.gp long_term.par
#
# data/long_term_<solver>.dat (compare writes it, each run on its own
# times): t [s], wall force [kN/m], run-up [m], the depth at each gauge [m],
# the run-up two thick [m].
# long_term.par: fig_title, t_end [s], depths (1: a third panel), bore (1: draw
# the bore theory's lines), bore_force [kN/m], bore_h1 [m], and three lists of
# curves, force_*, runup_* and depth_* (each: _n, and for each _file, _col,
# _lw, _dt, _lc (colour), _t (title)).
if (ARGC < 1) { print "usage: gnuplot -c long_term.gp long_term.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,900 font 'Sans,11'
set output 'long_term.png'
set multiplot layout (depths ? 3 : 2),1 title fig_title
set grid
set xrange [0:t_end]
set key top left
set datafile missing 'NaN'
set ylabel 'wall force [kN/m]'
# (gnuplot sizes the key for every title a plot command names, an empty
# iteration's too: the bore theory's lines are added only where drawn)
force = "for [k=1:force_n] force_file[k] u 1:force_col[k] w l lw force_lw[k] dt force_dt[k] lc rgb force_lc[k] t force_t[k]"
depth = "for [k=1:depth_n] depth_file[k] u 1:depth_col[k] w l lw depth_lw[k] dt depth_dt[k] lc rgb depth_lc[k] t depth_t[k]"
if (bore) {
  plot bore_force w l dt 2 lc rgb '#000000' t 'rho_0 g h_1^2/2 (bore theory)', @force
} else {
  plot @force
}
set ylabel 'run-up on the wall [m]'
if (!depths) { set xlabel 't [s]' }
plot for [k=1:runup_n] runup_file[k] u 1:runup_col[k] w l lw runup_lw[k] dt runup_dt[k] lc rgb runup_lc[k] t runup_t[k]
if (depths) {
  set xlabel 't [s]'
  set ylabel 'water depth [m]'
  if (bore) {
    plot bore_h1 w l dt 2 lc rgb '#000000' t 'h_1 (bore theory)', @depth
  } else {
    plot @depth
  }
}
unset multiplot
