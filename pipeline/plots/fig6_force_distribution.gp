# Fig. 6: P(f_n), f_n = F_n/<F_n>, (a) compressed states, (b) tapped states (legend by increasing
# Gamma). Mean over each state's snapshots, 95% CI.
W = 1200; H = 520; @TERM
f = data.'/force_histograms.csv'
nt = states(f, 'tapped'); nc = states(f, 'compressed')
set multiplot layout 1,2 title 'Fig. 6: distribution of normal contact forces (95% CI)'
set xlabel 'f_n = F_n / ⟨F_n⟩'; set ylabel 'P(f_n)'
set xrange [0:4]; set logscale y; set yrange [1e-3:*]
set title '(a) compressed'
if (nc > 0) {
  plot for [k=0:nc-1] f using 'x':(of('compressed', k, 'mean')):(of('compressed', k, 'ci')) with yerrorlines lt k+1 title label(f, 'compressed', k)
} else {
  @EMPTY
  set logscale y; set yrange [1e-3:*]
}
set title '(b) tapped (force slab)'
plot for [k=0:nt-1] f using 'x':(of('tapped', k, 'mean')):(of('tapped', k, 'ci')) with yerrorlines lt k+1 title label(f, 'tapped', k)
unset multiplot
