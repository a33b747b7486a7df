# gnuplot script written by crush-post; run in this folder: gnuplot impact_angle_vs_V.gp
set terminal pngcairo size 900,600 font 'sans,11'
set output 'impact_angle_vs_V.png'
set title "first impact angle to the normal (deg) against V (mean, 95 % CI band over seeds)\ntrend (Jonckheere-Terpstra, α 0.05): increases in 1 of 2 series (p ≤ 0.026)" noenhanced
set xlabel "V" noenhanced
set ylabel "first impact angle to the normal (deg)" noenhanced
set grid
set key below reverse Left font ',10'
set offsets graph 0.05, graph 0.05, 0, 0
set yrange [0:*]
plot 'impact_angle_vs_V.dat' index 0 using 1:3:4 with filledcurves fc lt 1 fs transparent solid 0.15 noborder notitle, 'impact_angle_vs_V.dat' index 0 using 1:2 with linespoints lt 1 lw 2 pt 7 title "rpm=1000" noenhanced, 'impact_angle_vs_V.dat' index 1 using 1:3:4 with filledcurves fc lt 2 fs transparent solid 0.15 noborder notitle, 'impact_angle_vs_V.dat' index 1 using 1:2 with linespoints lt 2 lw 2 pt 7 title "rpm=1500" noenhanced
unset output
set terminal svg size 900,600 font 'sans,11'
set output 'impact_angle_vs_V.svg'
set title "first impact angle to the normal (deg) against V (mean, 95 % CI band over seeds)\ntrend (Jonckheere-Terpstra, α 0.05): increases in 1 of 2 series (p ≤ 0.026)" noenhanced
set xlabel "V" noenhanced
set ylabel "first impact angle to the normal (deg)" noenhanced
set grid
set key below reverse Left font ',10'
set offsets graph 0.05, graph 0.05, 0, 0
set yrange [0:*]
plot 'impact_angle_vs_V.dat' index 0 using 1:3:4 with filledcurves fc lt 1 fs transparent solid 0.15 noborder notitle, 'impact_angle_vs_V.dat' index 0 using 1:2 with linespoints lt 1 lw 2 pt 7 title "rpm=1000" noenhanced, 'impact_angle_vs_V.dat' index 1 using 1:3:4 with filledcurves fc lt 2 fs transparent solid 0.15 noborder notitle, 'impact_angle_vs_V.dat' index 1 using 1:2 with linespoints lt 2 lw 2 pt 7 title "rpm=1500" noenhanced
unset output
