# Error against run time from sky-bench's CSV, log-log, one labelled marker per row and a line
# through each family's rows (in CSV order). y: p95 relative error (all channels) against the
# all-orders reference. Left: the 640x360 frame with every LUT rebuilt (total_ms: the atmosphere
# changed); right: the frame after the sun or camera moved (steady_ms: per-view LUT + sky pass).
#   gnuplot -e "csv='docs/bench/atmosphere.csv'; png='docs/bench/atmosphere.png'" tests/bench/plot_atmosphere.gp
if (!exists("csv") || !exists("png")) { print "set csv='FILE.csv' and png='FILE.png' with -e"; exit status 2 }

set terminal pngcairo size 2000,1000 font "DejaVu Sans,12" noenhanced
set output png
set datafile separator comma
set datafile columnheaders
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#e4e4e4"
set ylabel "p95 relative error vs all-orders reference, % (all channels)"
set format y "%g"
set format x "%g"
# The issue's accuracy target, p95 <= 3%.
set arrow 1 from graph 0, first 3 to graph 1, first 3 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "p95 target 3%" at graph 0.01, first 3.25 tc rgb "#555555" font ",10"

# One style per family; knob sweeps of a model share its colour as open markers without a line
# (each sweep point moves a different knob off the default, so they are not a series).
# Knob rows whose p95 is within 10% of their model's default row ("D def" / "H def") carry no
# label, so the cluster around the default stays readable; every row is in the CSV and the table.
stats csv using (strcol("id") eq "D def" ? column("err_p95") : 0) name "DDEF" nooutput
stats csv using (strcol("id") eq "H def" ? column("err_p95") : 0) name "HDEF" nooutput
near(base) = base > 0 && abs(column("err_p95") / base - 1) < 0.1
lab(unused) = ((strcol("family") eq "directional_knob" && near(DDEF_max)) || \
         (strcol("family") eq "hillaire_knob" && near(HDEF_max))) ? "" : strcol("id")
set label 2 "open markers: one knob off the default; those within 10% of the default's p95 are unlabelled (see CSV)" \
  at graph 0.01, graph 0.02 tc rgb "#555555" font ",10"

f(fam, c) = (strcol("family") eq fam) ? column(c) : NaN
y = 'column("err_p95") * 100'

set bmargin 10
set multiplot layout 1,2 title "sky-bench: error against run time, 640x360 on " . system("tail -n 1 '" . csv . "' | sed 's/.*,\"\\(.*\\)\"$/\\1/'")
do for [panel = 1:2] {
  xcol = panel == 1 ? "total_ms" : "steady_ms"
  set xlabel (panel == 1 ? "frame time, ms: every LUT rebuilt + per-view LUT + sky pass (wall after glFinish, median)" \
                         : "frame time, ms: per-view LUT + sky pass (sun or camera moved; wall after glFinish, median)")
  if (panel == 1) { set key at screen 0.5, 0.01 center bottom horizontal maxrows 2 box font ",11" } else { unset key }
  plot csv using (f("brute_force", xcol)):(@y) with linespoints pt 5 ps 1.6 lw 2 lc rgb "#d62728" title "brute force single scattering, primary x light steps", \
       '' using (f("hillaire", xcol)):(@y) with linespoints pt 7 ps 1.6 lw 2 lc rgb "#1f77b4" title "LUT, Hillaire MS: low / default / high", \
       '' using (f("hillaire_knob", xcol)):(@y) with points pt 6 ps 1.4 lw 1.5 lc rgb "#1f77b4" title "LUT, Hillaire MS: one knob off default", \
       '' using (f("directional", xcol)):(@y) with linespoints pt 9 ps 1.8 lw 2 lc rgb "#2ca02c" title "LUT, directional MS: low / default / high", \
       '' using (f("directional_knob", xcol)):(@y) with points pt 8 ps 1.4 lw 1.5 lc rgb "#2ca02c" title "LUT, directional MS: one knob off default", \
       '' using (f("per_pixel", xcol)):(@y) with linespoints pt 13 ps 1.6 lw 2 lc rgb "#9467bd" title "per-pixel LUT-fed march (directional MS), steps", \
       '' using (column(xcol)):(@y):(lab(0)) with labels offset 0.7,0.5 left font ",9" tc rgb "#333333" notitle
}
unset multiplot
