# field_peak.png: the peak of each solver's pressure field against time
# (../series_<solver>.csv: t, p_max [Pa]) over p_J, with p_J, the stopping
# shock of each water (Tait for the SPH, the linear EOS for OpenFOAM) and
# the paper's peaks (the rows of ../very_short.csv named paper-*).
#
#   cd figures && gnuplot -c field_peak.gp field_peak.par
#
# field_peak.par: fig_title, pJ [Pa], t_end_ms, shock_tait and shock_linear
# (over p_J), paper (1 to draw the paper's peaks), and the solvers' curves:
# curve_n, and for each curve_file, curve_lc (colour), curve_t (title).
if (ARGC < 1) { print "usage: gnuplot -c field_peak.gp field_peak.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,800 font 'Sans,11'
set output 'field_peak.png'
set datafile separator comma
set datafile columnheaders
set title fig_title.': peak of the pressure field'
set grid
set xlabel 't [ms]'
set ylabel 'p_{max} / p_J'
set xrange [0:t_end_ms]
set yrange [0:1.4]
set key bottom left
# very_short.csv: solver, c0, st [s], peak_pa, ...
paper_peak(who) = strcol(1) eq who ? 1e3*$3 : NaN
lines = "1 w l lw 1.5 lc rgb '#000000' t 'p_J', " . \
        "shock_tait w l dt 2 lc rgb '#1f77b4' t 'stopping shock, Tait (SPH water)', " . \
        "shock_linear w l dt 3 lc rgb '#d62728' t 'stopping shock, linear EOS (OpenFOAM water)', " . \
        "for [k=1:curve_n] curve_file[k] u (1e3*$1):($2/pJ) w l lw 2 lc rgb curve_lc[k] t curve_t[k]"
# (the key is sized for every title a plot names: the paper's only where drawn)
if (paper) {
  plot @lines, \
       '../very_short.csv' u (paper_peak('paper-sph')):($4/pJ) w p pt 7 ps 1.5 lc rgb '#1f77b4' t 'SPH (paper)', \
       '../very_short.csv' u (paper_peak('paper-flow3d')):($4/pJ) w p pt 5 ps 1.5 lc rgb '#d62728' t 'Flow3D (paper)'
} else {
  plot @lines
}
