# energy.png: the SPH run's energy budget against time (../energy.csv: t,
# kinetic, potential, elastic, inflow, removed, dissipated [J/m]): the
# change of the water's energy E = kinetic + potential + elastic, what the
# inflow brought in and the outflow took out, and what was dissipated, with
# the bore theory's rate of loss where the scene has a bore.
#
#   cd figures && gnuplot -c energy.gp energy.par
#
# energy.par: fig_title, t_end [s], jump (1: draw the bore theory's loss),
# jump_rate [kW/m].
if (ARGC < 1) { print "usage: gnuplot -c energy.gp energy.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,900 font 'Sans,11'
set output 'energy.png'
set datafile separator comma
set datafile columnheaders
stats '../energy.csv' u (($2+$3+$4)/1e3) every ::0::0 nooutput
E0 = STATS_min  # E(0) [kJ/m], the first row's
set multiplot layout 2,1 title fig_title.': SPH energy budget'
set grid
set xrange [0:t_end]
set key top left
set ylabel 'energy [kJ/m]'
plot '../energy.csv' u 1:(($2+$3+$4)/1e3-E0) w l lw 2 t 'E(t) - E(0)', '' u 1:($5/1e3) w l lw 2 t 'brought in by the inflow', \
     '' u 1:($6/1e3) w l lw 2 t 'taken out'
set xlabel 't [s]'
set ylabel 'dissipated [kJ/m]'
dissipated = "'../energy.csv' u 1:($7/1e3) w l lw 2 t 'E(0) + in - out - E(t)'"
# (the key is sized for every title a plot names: the loss line only where drawn)
if (jump) {
  plot @dissipated, jump_rate * x w l dt 2 lc rgb '#000000' t 'the bore theory''s loss (from t = 0)'
} else {
  plot @dissipated
}
unset multiplot
