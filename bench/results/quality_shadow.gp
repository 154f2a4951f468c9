set terminal pngcairo size 900,600 noenhanced
set output 'bench/results/quality_shadow.png'
set title 'Shadow maps: error against run time (labels: soft taps; hard: map size)'
set xlabel 'frame time / Scientific frame time (llvmpipe, median of interleaved pairs)'
set ylabel 'RMSE (1/255) vs shadow rays, 3al1'
set grid
set key top right box opaque
plot 'bench/results/quality_shadow.dat' index 0 using 1:2 with linespoints pt 7 lc rgb '#1f77b4' title 'hard (labels: map size)', '' index 0 using 1:2:3 with labels offset 0.8,0.6 notitle, 'bench/results/quality_shadow.dat' index 1 using 1:2 with linespoints pt 7 lc rgb '#ff7f0e' title 'soft, map 1024', '' index 1 using 1:2:3 with labels offset 0.8,0.6 notitle, 'bench/results/quality_shadow.dat' index 2 using 1:2 with linespoints pt 7 lc rgb '#2ca02c' title 'soft, map 2048', '' index 2 using 1:2:3 with labels offset 0.8,0.6 notitle, 'bench/results/quality_shadow.dat' index 3 using 1:2 with linespoints pt 7 lc rgb '#9467bd' title 'soft, map 256', '' index 3 using 1:2:3 with labels offset 0.8,0.6 notitle, 'bench/results/quality_shadow.dat' index 4 using 1:2 with linespoints pt 7 lc rgb '#8c564b' title 'soft, map 512', '' index 4 using 1:2:3 with labels offset 0.8,0.6 notitle, '' index 5 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front', '' index 6 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'red' title 'pick for mid-range'
