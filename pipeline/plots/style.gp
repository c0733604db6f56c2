# Shared by every figure. The Makefile sets data (the data directory), out (the output path
# without extension) and fmt ('svg' or 'png'); a figure sets W and H and runs @TERM.
set encoding utf8
set datafile separator ','
set datafile columnheaders
TERM = "if (fmt eq 'svg') { set terminal svg size W,H dynamic enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size W,H enhanced font 'DejaVu Sans,10' }; set output out.'.'.fmt"
set grid lc rgb '#dddddd'
set key box opaque samplen 2 font ',10'
set style data linespoints
set pointsize 0.8
set bars small

tapped = data.'/tapped.csv'        # sql/tapped.sql: one row per tapped state, increasing Gamma
mean(q) = column(q.'_mean')
# Error bars are the correlation-aware 95% CI (the data files' ci; the paper's is ci_paper). An
# undefined CI (one packing, or a value the protocol sets) is an empty field: no bar.
nobar(v) = (v == v ? v : 0)
ci(q) = nobar(column(q.'_ci'))

# States of a long-form CSV (role,k,label,...): the k of a role present in it ("0 1 3"; a state
# can be missing, e.g. P(f_n) of a packing without forces), and the legend of one.
ks(file, role) = system(sprintf("awk -F, '$1 == \"%s\" { print $2 }' %s | sort -nu | tr '\\n' ' '", role, file))
label(file, role, k) = system(sprintf("awk -F, '$1 == \"%s\" && $2 == %d { gsub(/\"/, \"\", $3); print $3; exit }' %s", role, k, file))
# A column of the rows of one state (role, k) and quantity q (NaN elsewhere, so not plotted).
of(role, k, c) = (strcol('role') eq role && column('k') == k) ? column(c) : NaN
ofq(role, k, q, c) = (strcol('q') eq q) ? of(role, k, c) : NaN
set style increment user
do for [i=1:8] { set linetype i pt (i % 7) + 4 }

# A panel of quantity q (a netan summary column stem) against Gamma, with 95% CI bars.
VSGAMMA = "unset key; set logscale x; stats tapped using 'gamma' nooutput; set xrange [STATS_min / 1.3 : STATS_max * 1.3]; set xlabel 'Γ (tap intensity)'; plot tapped using 'gamma':(mean(q)):(ci(q)) with yerrorlines lt 1 pt 7 notitle"
# The same quantity against phi, with arrows in the direction of increasing Gamma and labels.
VSPHI = "unset key; unset logscale x; set xrange [*:*]; set xlabel 'φ'; x1 = NaN; y1 = NaN; plot tapped using (mean('phi')):(mean(q)):(ci('phi')):(ci(q)) with xyerrorbars lt 1 pt 7 notitle, '' using (x0 = x1, x1 = mean('phi'), x0):(y0 = y1, y1 = mean(q), y0):(x1 - x0):(y1 - y0) with vectors head filled size screen 0.01,20 lc rgb '#999999' notitle, '' using (mean('phi')):(mean(q)):(sprintf('Γ=%g', column('gamma'))) with labels offset char 0.9,0.6 font ',8' tc rgb '#555555' notitle"
# An empty panel saying so (no compressed run in the sweep); leaves y linear and autoscaled.
EMPTY = "set label 1 'no compressed packing in this sweep' at graph 0.5, 0.5 center; unset key; unset logscale y; set yrange [0:1]; plot 2 notitle; unset label 1; set key; set yrange [*:*]"
