# pareto.png: the study's error against computing time, one panel per
# metric, each solver's runs as points and its non-dominated settings as a
# line (data/pareto_<metric>_<solver>.dat and data/front_<metric>_<solver>.dat:
# CT [s], |error|).
#
#   cd <study folder> && gnuplot -c pareto.gp pareto.par
#
# pareto.par: rows, cols (the panels' layout), the panels: panel_n, and for
# each panel (the metric) and panel_solvers (the solvers it has, e.g.
# 'sph foam'); colour_sph, colour_foam.
if (ARGC < 1) { print "usage: gnuplot -c pareto.gp pareto.par"; exit status 2 }
load ARG1
set terminal pngcairo size 480*cols,400*rows font ',10'
set output 'pareto.png'
set multiplot layout rows,cols title 'Error against computing time (CT as study.md states it); lines: the non-dominated settings'
set logscale xy
set xlabel 'CT [s]'
set ylabel '|error|'
set grid
set key top right
set format y '%g'
set termoption noenhanced
colour(s) = s eq 'sph' ? colour_sph : colour_foam
name(s) = s eq 'sph' ? 'SPH' : 'OpenFOAM'
file(kind, i, s) = 'data/'.kind.'_'.panel[i].'_'.s.'.dat'
do for [i=1:panel_n] {
  set title panel[i]
  S = panel_solvers[i]
  plot for [k=1:words(S)] file('pareto', i, word(S, k)) w p pt 7 ps 1 lc rgb colour(word(S, k)) t name(word(S, k)), \
       for [k=1:words(S)] file('front', i, word(S, k)) w l lw 2 lc rgb colour(word(S, k)) notitle
}
unset multiplot
