# stability.png: the study's stability map, one row per stability sweep and
# one square per run in the order run, coloured by its outcome
# (data/stability.dat: column, row, outcome code 0-4, the run's value).
#
#   cd <study folder> && gnuplot -c stability.gp stability.par
#
# stability.par: columns (the longest sweep's runs), and the sweeps: group_n
# and group (each row's name).
if (ARGC < 1) { print "usage: gnuplot -c stability.gp stability.par"; exit status 2 }
load ARG1
set terminal pngcairo size 1200,120+70*group_n font ',10'
set output 'stability.png'
set title 'Stability map: each run of a sweep, in the order run'
set ytics (group[1] 0)
do for [i=2:group_n] { set ytics add (group[i] i-1) }
set yrange [-0.7:group_n-0.3]
set xrange [-0.7:columns-0.3]
unset xtics
set palette defined (0 '#2ca02c', 1 '#d62728', 2 '#ff7f0e', 3 '#9467bd', 4 '#bbbbbb')
set cbrange [0:4]
unset colorbox
set key outside bottom horizontal
set lmargin 22
set termoption noenhanced
array outcome[5] = ['ran to its end', 'stopped by a check', 'refused by the scene', 'hung (a bug)', \
                    'not run (budget, or the sweep failed before)']
plot 'data/stability.dat' u 1:2:3 w p pt 5 ps 5 lc palette notitle, '' u 1:2:4 w labels offset 0,-1.6 font ',8' notitle, \
     for [c=0:4] NaN w p pt 5 ps 2 lc palette cb c t outcome[c+1]
