# short_term.png: the short term against time, SPH beside OpenFOAM: the
# wall force, the run-up (and the run-up two particles or cells thick) and
# the water at the floor (the cavitated area).
#
#   cd figures && gnuplot -c short_term.gp short_term.par
#
# data/short_term.dat (compare writes it, the runs on one time grid): t [ms],
# wall force SPH, OpenFOAM [kN/m], run-up SPH, OpenFOAM [m], area at the floor
# SPH, OpenFOAM [m2/m], run-up two thick SPH, OpenFOAM [m].
# short_term.par: fig_title, t_end_ms, colour_sph, colour_foam.
if (ARGC < 1) { print "usage: gnuplot -c short_term.gp short_term.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,800 font 'Sans,11'
set output 'short_term.png'
set multiplot layout 3,1 title fig_title.': short term'
set grid
set xrange [0:t_end_ms]
set key top right
set datafile missing 'NaN'
set ylabel 'wall force [kN/m]'
plot 'data/short_term.dat' u 1:2 w l lw 2 lc rgb colour_sph t 'SPH', '' u 1:3 w l lw 2 lc rgb colour_foam t 'OpenFOAM'
set ylabel 'run-up on the wall [m]'
plot 'data/short_term.dat' u 1:4 w l lw 2 lc rgb colour_sph t 'SPH', '' u 1:5 w l lw 2 lc rgb colour_foam t 'OpenFOAM', \
     '' u 1:8 w l lw 1 dt 2 lc rgb colour_sph t 'SPH, two thick', '' u 1:9 w l lw 1 dt 2 lc rgb colour_foam t 'OpenFOAM, two thick'
set xlabel 't [ms]'
set ylabel 'water at the floor [m2/m]'
plot 'data/short_term.dat' u 1:6 w l lw 2 lc rgb colour_sph t 'SPH', '' u 1:7 w l lw 2 lc rgb colour_foam t 'OpenFOAM'
unset multiplot
