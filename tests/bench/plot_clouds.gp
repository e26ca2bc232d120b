# Cloud error against cost (sky-bench --clouds): relative RMSE of the single-scattering cloud
# layer against the CPU reference, against the per-frame cloud passes' wall time at 320x180.
# gnuplot -e "csv='docs/bench/clouds.csv'; png='docs/bench/clouds.png'" tests/bench/plot_clouds.gp
set datafile separator ","
set terminal pngcairo size 900,600 font ",10"
set output png
set title "clouds: error against cost (llvmpipe, 320x180 cost, 160x90 error vs the CPU reference)"
set xlabel "per-frame cloud passes, wall ms at 320x180"
set ylabel "relative RMSE of L_c (single scattering)"
set logscale xy
set grid
set key off
plot csv using 14:21 every ::1 with points pt 7 ps 1.2 lc rgb "#1f77b4", \
     csv using 14:21:1 every ::1 with labels offset 0.8,0.6 left font ",8" tc rgb "#333333"
