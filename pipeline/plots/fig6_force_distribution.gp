# Fig. 6: P(f_n), f_n = F_n/<F_n>, (a) compressed states, (b) tapped states (legend by increasing
# Gamma). Mean over each state's snapshots, 95% CI allowing for correlated taps. A packing without forces has no P(f_n).
W = 1200; H = 520; @TERM
f = data.'/force_histograms.csv'
KT = ks(f, 'tapped'); KC = ks(f, 'compressed')
set multiplot layout 1,2 title 'Fig. 6: distribution of normal contact forces (95% CI allowing for correlated taps)'
set xlabel 'f_n = F_n / ⟨F_n⟩'; set ylabel 'P(f_n)'
set xrange [0:4]; set logscale y; set yrange [1e-3:*]
set title '(a) compressed'
if (words(KC) > 0) {
  plot for [w in KC] f using 'x':(of('compressed', int(w), 'mean')):(nobar(of('compressed', int(w), 'ci'))) with yerrorlines lt int(w)+1 title label(f, 'compressed', int(w))
} else {
  @EMPTY
  set logscale y; set yrange [1e-3:*]
}
set title '(b) tapped (force slab)'
plot for [w in KT] f using 'x':(of('tapped', int(w), 'mean')):(nobar(of('tapped', int(w), 'ci'))) with yerrorlines lt int(w)+1 title label(f, 'tapped', int(w))
unset multiplot
