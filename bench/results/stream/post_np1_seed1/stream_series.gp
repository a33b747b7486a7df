# gnuplot script written by crush-post; run in this folder: gnuplot stream_series.gp
set terminal pngcairo size 900,600 font 'sans,11'
set output 'stream_series.png'
set multiplot layout 3,1 title "stream: np1.seed1 (steady state shaded)" noenhanced
set grid
set lmargin 10
set rmargin 10
set xrange [0:*]
set autoscale xfixmax
set object 1 rect from 40, graph 0 to 60, graph 1 fc rgb '#e0f0e0' behind
set ylabel 'kg/s'
set format x ''
plot 'stream_series.dat' using 1:2 with steps lw 2 title 'fed', '' using 1:3 with steps lw 2 title 'discharged'
set ylabel 'hold-up (kg)'
set y2label 'power (W)'
set y2tics
plot 'stream_series.dat' using 1:4 with steps lw 2 title 'hold-up', '' using 1:5 axes x1y2 with steps lw 2 title 'rotor power'
unset y2tics
unset y2label
set format x '%g'
set xlabel 'time (ms)'
set ylabel 'broken per pass'
set yrange [0:1]
plot 'stream_series.dat' using 1:6 with points pt 7 title 'mass fraction broken (by feed time)'
unset multiplot
unset output
