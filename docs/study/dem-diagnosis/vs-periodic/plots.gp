set terminal pngcairo size 1200,800 noenhanced
set key outside right top
set grid
set output 'residuals_speed.png'
set multiplot layout 2,1 title 'Residuals (measured - prediction) against speed n [rpm]'
set xlabel 'speed n [rpm]'
set ylabel 'Q residual [t/h]'
plot 'samples.dat' using 2:($5-$7) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 2:($5-$9) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P residual [kW]'
plot 'samples.dat' using 2:($6-$8) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 2:($6-$10) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
set output 'residuals_time.png'
set multiplot layout 2,1 title 'Residuals (measured - prediction) against time of operation [s] (gaps between runs removed)'
set xlabel 'time of operation [s] (gaps between runs removed)'
set ylabel 'Q residual [t/h]'
plot 'samples.dat' using 12:($5-$7) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 12:($5-$9) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P residual [kW]'
plot 'samples.dat' using 12:($6-$8) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 12:($6-$10) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
set output 'residuals_level.png'
set multiplot layout 2,1 title 'Residuals (measured - prediction) against hopper level [-]'
set xlabel 'hopper level [-]'
set ylabel 'Q residual [t/h]'
plot 'samples.dat' using 3:($5-$7) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 3:($5-$9) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P residual [kW]'
plot 'samples.dat' using 3:($6-$8) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 3:($6-$10) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
set output 'residuals_hours.png'
set multiplot layout 2,1 title 'Residuals (measured - prediction) against operating hours [h]'
set xlabel 'operating hours [h]'
set ylabel 'Q residual [t/h]'
plot 'samples.dat' using 4:($5-$7) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 4:($5-$9) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P residual [kW]'
plot 'samples.dat' using 4:($6-$8) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 4:($6-$10) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
set output 'side_by_side_speed.png'
set multiplot layout 2,1 title 'Measured, model and extended model against speed'
set xlabel 'speed n [rpm]'
set ylabel 'Q [t/h]'
plot 'samples.dat' using 2:5 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', 'model_curve.dat' using 1:2 with lines lw 2 lc rgb '#d62728' title 'model', 'samples.dat' using 2:9 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P [kW]'
plot 'samples.dat' using 2:6 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', 'model_curve.dat' using 1:3 with lines lw 2 lc rgb '#d62728' title 'model', 'samples.dat' using 2:10 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
set output 'side_by_side_time.png'
set multiplot layout 2,1 title 'Measured, model and extended model in time (hold-out shaded)'
set xlabel 'time of operation [s] (gaps between runs removed)'
set ylabel 'Q [t/h]'
set object 1 rect from 13.998372, graph 0 to 19.897685, graph 1 fc rgb '#eeeeee' behind
plot 'samples.dat' using 12:5 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', '' using 12:7 with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 12:9 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
set ylabel 'P [kW]'
plot 'samples.dat' using 12:6 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', '' using 12:8 with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', '' using 12:10 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'
unset multiplot
unset object 1
