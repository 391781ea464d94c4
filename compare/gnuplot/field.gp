# field_<ST>.png: the pressure field of the water at one snapshot time, one
# panel per solver (SPH left, OpenFOAM right), one diverging colour scale
# with white at p = 0, from the lowest water pressure (tension down to -p_J)
# to the highest (p_J at least).
#
#   cd figures && gnuplot -c field.gp field_<ST>.par
#
# field_<ST>.par: png, fig_title, x0, L, ytop [m], cb_lo, cb_hi [MPa], and
# the panels: panel_file_n, and for each panel_file (data/field_<solver>_<ST>.dat:
# x, y [m], p [MPa]), panel_t (title), panel_half (half a particle or cell, m).
if (ARGC < 1) { print "usage: gnuplot -c field.gp field_ST.par"; exit status 2 }
load ARG1
set terminal pngcairo size 900*panel_file_n,400 font 'Sans,11'
set output png
set multiplot layout 1,panel_file_n title fig_title
set xrange [x0:L]
set yrange [0:ytop]
set size ratio -1
set xlabel 'x [m]'
set ylabel 'y [m]'
set cblabel 'p [MPa]'
set cbrange [cb_lo:cb_hi]
set palette defined (cb_lo '#313695', 0.5*cb_lo '#74add1', 0 '#f7f7f7', 0.35*cb_hi '#fee090', 0.7*cb_hi '#f46d43', cb_hi '#a50026')
set style fill solid noborder
set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb '#c8c8c8' fs solid noborder
do for [k=1:panel_file_n] {
  set title panel_t[k]
  plot panel_file[k] u 1:2:(panel_half[k]):(panel_half[k]):3 w boxxy lc palette notitle
}
unset multiplot
