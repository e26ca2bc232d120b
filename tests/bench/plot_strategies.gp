# Error against CPU time of every participating-media strategy on one scene, from the CSV of
# `sky-ref strategies`, log-log. y: the relative RMS error (column rel_rmse: unbiased strategies
# their standard error, biased ones sqrt(SE^2 + bias^2) with bias^2 = max(0, error^2 - SE^2 -
# truth_se^2), deterministic ones |error|); x: process CPU seconds of the run. One line per
# strategy through its budget levels (x4 each). Dotted grey lines: constant efficiency
# 1 / (relative MSE x time) = 1, 10^2, 10^4, 10^6 s^-1 (y = (E t)^-1/2); a strategy's efficiency
# is the line it reaches. Left: the radiance; right: the transmittance of the scene's shadow ray.
#   gnuplot -e "csv='docs/strategies/strategies.csv'; scene='cloud'; png='docs/strategies/strategies_cloud.png'" \
#           tests/bench/plot_strategies.gp
if (!exists("csv") || !exists("png") || !exists("scene")) { print "set csv='FILE.csv', scene='NAME' and png='FILE.png' with -e"; exit status 2 }

# libgd's indexed PNG: a fifth of pngcairo's bytes for line plots.
set terminal png size 1100,420 font "DejaVu Sans,8" noenhanced
set output png
set datafile separator comma
set datafile columnheaders
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#e4e4e4"
set format y "%g"
set format x "%g"
set xlabel "CPU seconds (all threads)"
set key outside right top spacing 1.0 font ",7"

radiance = "uniform analytic march-fixed march-adaptive delta-global delta-grid delta-kdtree delta-native " . \
           "delta-kdtree-residual delta-kdtree-tracklength photon-map photon-map-small photon-map-progressive orders"
transmit = "march-fixed march-adaptive track-length-global track-length-grid track-length-kdtree track-length-native " . \
           "ratio-global ratio-grid ratio-kdtree ratio-native residual-ratio-global residual-ratio-grid " . \
           "residual-ratio-kdtree residual-ratio-native"
# Colours: the samplers (uniform, analytic, marching) warm, the trackers blue-green, the photon
# maps purple, orders black; dashed where the strategy is biased.
colour(s) = s eq "uniform" ? "#d62728" : s eq "analytic" ? "#ff7f0e" : s eq "march-fixed" ? "#8c564b" : \
            s eq "march-adaptive" ? "#e377c2" : s eq "delta-global" || s eq "ratio-global" ? "#1f77b4" : \
            s eq "delta-grid" || s eq "ratio-grid" ? "#17becf" : s eq "delta-kdtree" || s eq "ratio-kdtree" ? "#2ca02c" : \
            s eq "delta-native" || s eq "ratio-native" ? "#bcbd22" : s eq "delta-kdtree-residual" || s eq "residual-ratio-kdtree" ? "#98df8a" : \
            s eq "delta-kdtree-tracklength" || s eq "track-length-kdtree" ? "#7f7f7f" : s eq "photon-map" ? "#9467bd" : \
            s eq "photon-map-small" ? "#c5b0d5" : s eq "photon-map-progressive" ? "#6a3d9a" : s eq "orders" ? "#000000" : \
            s eq "track-length-global" ? "#aec7e8" : s eq "track-length-grid" ? "#9edae5" : s eq "track-length-native" ? "#dbdb8d" : \
            s eq "residual-ratio-global" ? "#6baed6" : s eq "residual-ratio-grid" ? "#66c2a4" : "#b5b56a"
dashed(s) = (s[1:5] eq "march" || s[1:6] eq "photon" || s eq "orders") ? 2 : 1
pick(q, s) = (strcol("scene") eq scene && strcol("quantity") eq q && strcol("strategy") eq s) ? column("cpu_s") : 1/0
iso(E, t) = 1 / sqrt(E * t)

set multiplot layout 1,2 title sprintf("%s: relative RMS error against CPU time (sky-ref strategies)", scene)
set ylabel "relative RMS error of the radiance"
set xrange [1e-3:200]
set yrange [1e-4:3]
do for [k=0:3] { set label 20+k sprintf("E = 1e%d/s", 2*k) at 150, iso(100.0**k, 150) right offset 0,0.6 tc rgb "#707070" font ",8" }
plot for [s in radiance] csv using (pick("radiance", s)):(column("rel_rmse")) with linespoints \
     lw 1.6 pt 7 ps 0.8 dt dashed(s) lc rgb colour(s) title s, \
     for [k=0:3] iso(100.0**k, x) with lines dt 3 lw 1.2 lc rgb "#909090" notitle
set ylabel "relative RMS error of the shadow ray's transmittance"
set xrange [*:*]
set yrange [*:*]
do for [k=0:3] { unset label 20+k }
stats csv using ((strcol("scene") eq scene && strcol("quantity") eq "transmittance") ? 1 : 0) name "NT" nooutput
if (NT_sum > 0) {
  set xrange [1e-6:100]
  set yrange [1e-7:3]
  do for [k=0:3] { set label 20+k sprintf("E = 1e%d/s", 2*k) at 70, iso(100.0**k, 70) right offset 0,0.6 tc rgb "#707070" font ",8" }
  plot for [s in transmit] csv using (pick("transmittance", s)):(column("rel_rmse")) with linespoints \
       lw 1.6 pt 7 ps 0.8 dt dashed(s) lc rgb colour(s) title s, \
       for [k=0:3] iso(100.0**k, x) with lines dt 3 lw 1.2 lc rgb "#909090" notitle
} else {
  set label 10 "no transmittance rows for this scene" at graph 0.5, 0.5 center
  set xrange [1e-3:1]
  set yrange [1e-3:1]
  plot 1/0 notitle
}
unset multiplot
