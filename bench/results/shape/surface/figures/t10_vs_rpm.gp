# gnuplot script written by crush-post; run in this folder: gnuplot t10_vs_rpm.gp
set terminal pngcairo size 900,600 font 'sans,11'
set output 't10_vs_rpm.png'
set title "t10 (%) against rpm (mean, 95 % CI band over seeds)\ntrend (Jonckheere-Terpstra, α 0.05): increases in 7 of 7 series (p ≤ 0.0015)" noenhanced
set xlabel "rpm" noenhanced
set ylabel "t10 (%)" noenhanced
set grid
set key below reverse Left font ',10'
set offsets graph 0.05, graph 0.05, 0, 0
set yrange [0:*]
plot 't10_vs_rpm.dat' index 0 using 1:3:4 with filledcurves fc lt 1 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 0 using 1:2 with linespoints lt 1 lw 2 pt 7 title "shape=1" noenhanced, 't10_vs_rpm.dat' index 1 using 1:3:4 with filledcurves fc lt 2 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 1 using 1:2 with linespoints lt 2 lw 2 pt 7 title "shape=2" noenhanced, 't10_vs_rpm.dat' index 2 using 1:3:4 with filledcurves fc lt 3 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 2 using 1:2 with linespoints lt 3 lw 2 pt 7 title "shape=3" noenhanced, 't10_vs_rpm.dat' index 3 using 1:3:4 with filledcurves fc lt 4 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 3 using 1:2 with linespoints lt 4 lw 2 pt 7 title "shape=4" noenhanced, 't10_vs_rpm.dat' index 4 using 1:3:4 with filledcurves fc lt 5 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 4 using 1:2 with linespoints lt 5 lw 2 pt 7 title "shape=5" noenhanced, 't10_vs_rpm.dat' index 5 using 1:3:4 with filledcurves fc lt 6 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 5 using 1:2 with linespoints lt 6 lw 2 pt 7 title "shape=6" noenhanced, 't10_vs_rpm.dat' index 6 using 1:3:4 with filledcurves fc lt 7 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 6 using 1:2 with linespoints lt 7 lw 2 pt 7 title "shape=7" noenhanced
unset output
set terminal svg size 900,600 font 'sans,11'
set output 't10_vs_rpm.svg'
set title "t10 (%) against rpm (mean, 95 % CI band over seeds)\ntrend (Jonckheere-Terpstra, α 0.05): increases in 7 of 7 series (p ≤ 0.0015)" noenhanced
set xlabel "rpm" noenhanced
set ylabel "t10 (%)" noenhanced
set grid
set key below reverse Left font ',10'
set offsets graph 0.05, graph 0.05, 0, 0
set yrange [0:*]
plot 't10_vs_rpm.dat' index 0 using 1:3:4 with filledcurves fc lt 1 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 0 using 1:2 with linespoints lt 1 lw 2 pt 7 title "shape=1" noenhanced, 't10_vs_rpm.dat' index 1 using 1:3:4 with filledcurves fc lt 2 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 1 using 1:2 with linespoints lt 2 lw 2 pt 7 title "shape=2" noenhanced, 't10_vs_rpm.dat' index 2 using 1:3:4 with filledcurves fc lt 3 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 2 using 1:2 with linespoints lt 3 lw 2 pt 7 title "shape=3" noenhanced, 't10_vs_rpm.dat' index 3 using 1:3:4 with filledcurves fc lt 4 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 3 using 1:2 with linespoints lt 4 lw 2 pt 7 title "shape=4" noenhanced, 't10_vs_rpm.dat' index 4 using 1:3:4 with filledcurves fc lt 5 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 4 using 1:2 with linespoints lt 5 lw 2 pt 7 title "shape=5" noenhanced, 't10_vs_rpm.dat' index 5 using 1:3:4 with filledcurves fc lt 6 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 5 using 1:2 with linespoints lt 6 lw 2 pt 7 title "shape=6" noenhanced, 't10_vs_rpm.dat' index 6 using 1:3:4 with filledcurves fc lt 7 fs transparent solid 0.15 noborder notitle, 't10_vs_rpm.dat' index 6 using 1:2 with linespoints lt 7 lw 2 pt 7 title "shape=7" noenhanced
unset output
