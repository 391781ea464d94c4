# wall_pressure.png: the wall pressure at the bed probe and at mid-depth
# against time, every solver's probes (../wall_pressure_<solver>.csv, Pa,
# one column per probe height) over p_J, the acoustic series dashed.
#
#   cd figures && gnuplot -c wall_pressure.gp wall_pressure.par
#
# wall_pressure.par (compare writes it): fig_title, pJ [Pa], t_end_ms,
# tA_ms (h0/c0), bed_col and mid_col (the two probes' CSV columns),
# bed_y and mid_y (their heights, as text), and the curves: curve_n, and
# for each curve_file, curve_lw, curve_dt, curve_lc (colour), curve_t (title).
if (ARGC < 1) { print "usage: gnuplot -c wall_pressure.gp wall_pressure.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,800 font 'Sans,11'
set output 'wall_pressure.png'
set datafile separator comma
set datafile columnheaders
set multiplot layout 2,1 title fig_title
set grid
set xrange [0:t_end_ms]
set ylabel 'p / p_J'
set key top right
set arrow 1 from tA_ms, graph 0 to tA_ms, graph 1 nohead dt 2 lc rgb '#888888'
set title 'wall pressure at y = '.bed_y.' m (bed probe); dashed: t = h0/c0'
plot for [k=1:curve_n] curve_file[k] u (1e3*$1):(column(bed_col)/pJ) w l lw curve_lw[k] dt curve_dt[k] lc rgb curve_lc[k] t curve_t[k]
set title 'wall pressure at y = '.mid_y.' m (mid-depth); dashed: t = h0/c0'
set xlabel 't [ms]'
plot for [k=1:curve_n] curve_file[k] u (1e3*$1):(column(mid_col)/pJ) w l lw curve_lw[k] dt curve_dt[k] lc rgb curve_lc[k] t curve_t[k]
unset multiplot
