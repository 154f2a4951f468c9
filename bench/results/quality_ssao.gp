set terminal pngcairo size 900,600 noenhanced
set output '/tmp/qb/quality_ssao.png'
set title 'SSAO: error against run time (labels: samples; Bn: blur size at 16 samples)'
set xlabel 'frame time / Scientific frame time (llvmpipe, median of interleaved pairs)'
set ylabel 'RMSE of applied occlusion vs ray-traced AO'
set grid
set key top right box opaque
plot '/tmp/qb/quality_ssao.dat' index 0 using 1:2 with linespoints pt 7 lc rgb '#1f77b4' title '16 samples, blur 2/6/8, full', '' index 0 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_ssao.dat' index 1 using 1:2 with linespoints pt 7 lc rgb '#ff7f0e' title 'blur 0, full', '' index 1 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_ssao.dat' index 2 using 1:2 with linespoints pt 7 lc rgb '#2ca02c' title 'blur 0, half', '' index 2 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_ssao.dat' index 3 using 1:2 with linespoints pt 7 lc rgb '#9467bd' title 'blur 4, full', '' index 3 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_ssao.dat' index 4 using 1:2 with linespoints pt 7 lc rgb '#8c564b' title 'blur 4, half', '' index 4 using 1:2:3 with labels offset 0.8,0.6 notitle, '' index 5 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front', '' index 6 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'red' title 'pick for mid-range'
