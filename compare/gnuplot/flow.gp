# flow_<ST>.png: the water at one snapshot time coloured by its speed, one
# panel per solver, one above the other.
#
#   cd figures && gnuplot -c flow.gp flow_<ST>.par
#
# flow_<ST>.par: png, fig_title, L, ytop [m], cb_max [m/s], and the panels:
# panel_file_n, and for each panel_file (data/flow_<solver>_<ST>.dat: x, y [m],
# |v| [m/s]), panel_t (title), panel_half (half a particle or cell, m).
if (ARGC < 1) { print "usage: gnuplot -c flow.gp flow_ST.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1400,420*panel_file_n font 'Sans,11'
set output png
set multiplot layout panel_file_n,1 title fig_title
set xrange [0:L]
set yrange [0:ytop]
set size ratio -1
set xlabel 'x [m]'
set ylabel 'y [m]'
set cblabel '|v| [m/s]'
set cbrange [0:cb_max]
set palette rgb 33,13,10
set style fill solid noborder
do for [k=1:panel_file_n] {
  set title panel_t[k]
  plot panel_file[k] u 1:2:(panel_half[k]):(panel_half[k]):3 w boxxy lc palette notitle
}
unset multiplot
