set terminal pngcairo size 900,600 noenhanced
set output '/tmp/qb/quality_dof.png'
set title 'Five-layer DoF: error against run time (labels: sigma px)'
set xlabel 'frame time / Scientific frame time (llvmpipe, median of interleaved pairs)'
set ylabel 'RMSE of colour vs thin-lens accumulation'
set grid
set key top right box opaque
plot '/tmp/qb/quality_dof.dat' index 0 using 1:2 with linespoints pt 7 lc rgb '#1f77b4' title 'near+far [0.1,0.2,0.4,0.6], full', '' index 0 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_dof.dat' index 1 using 1:2 with linespoints pt 7 lc rgb '#ff7f0e' title 'near+far [0.1,0.2,0.4,0.6], half', '' index 1 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_dof.dat' index 2 using 1:2 with linespoints pt 7 lc rgb '#2ca02c' title 'paper [0,0,0.7,0.9], full', '' index 2 using 1:2:3 with labels offset 0.8,0.6 notitle, '/tmp/qb/quality_dof.dat' index 3 using 1:2 with linespoints pt 7 lc rgb '#9467bd' title 'paper [0,0,0.7,0.9], half', '' index 3 using 1:2:3 with labels offset 0.8,0.6 notitle, '' index 4 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front', '' index 5 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'red' title 'pick for mid-range'
