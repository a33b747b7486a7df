# gnuplot script written by crush-post; run in this folder: gnuplot number_classes_shape2.gp
set terminal pngcairo size 900,600 font 'sans,11'
set output 'number_classes_shape2.png'
set title "number distribution, shape 2 (mean ± 95 % CI over seeds)" noenhanced
set xlabel 'size (mm), √2 classes'
set ylabel "fragments per class"
set logscale x
set grid
set xrange [0.00469563097:29.5570635]
set yrange [0:*]
set key below font ',10'
plot 'number_classes_shape2.dat' index 0 using 1:4:5:6 with yerrorlines pt 7 ps 0.8 title "rpm=1000" noenhanced, 'number_classes_shape2.dat' index 1 using 1:4:5:6 with yerrorlines pt 7 ps 0.8 title "rpm=1500" noenhanced
unset output
set terminal svg size 900,600 font 'sans,11'
set output 'number_classes_shape2.svg'
set title "number distribution, shape 2 (mean ± 95 % CI over seeds)" noenhanced
set xlabel 'size (mm), √2 classes'
set ylabel "fragments per class"
set logscale x
set grid
set xrange [0.00469563097:29.5570635]
set yrange [0:*]
set key below font ',10'
plot 'number_classes_shape2.dat' index 0 using 1:4:5:6 with yerrorlines pt 7 ps 0.8 title "rpm=1000" noenhanced, 'number_classes_shape2.dat' index 1 using 1:4:5:6 with yerrorlines pt 7 ps 0.8 title "rpm=1500" noenhanced
unset output
