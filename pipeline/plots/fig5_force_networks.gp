# Fig. 5: force networks F_n > f* <F_n> against f*: <l>, giant component and polygons, for the
# jammed compressed packing (left; the densest compressed state) and the tapped states (right;
# polygons for the densest tapped state). 95% CI over each state's snapshots, allowing for correlated taps.
W = 1200; H = 1200; @TERM
f = data.'/force_networks.csv'
KT = ks(f, 'tapped'); KC = ks(f, 'compressed')
kc = words(KC) > 0 ? int(word(KC, words(KC))) : -1
# Densest tapped state: the largest phi among the legends (they end in "phi = x)").
kt = int(system(sprintf("awk -F, '$1 == \"tapped\" { split($3, a, \"= \"); v = a[3] + 0; if (v > best) { best = v; k = $2 } } END { print k + 0 }' %s", f)))
set multiplot layout 3,2 title 'Fig. 5: force networks against the threshold f^* = F_{th}/⟨F_n⟩ (95% CI allowing for correlated taps)'
set xlabel 'f^*'
set xrange [0:3]
ylabels = "'⟨l⟩ [edges]' 'giant component / grains at f^* = 0'"
qs = 'l gc'
do for [row=1:2] {
  q = word(qs, row); set ylabel word(ylabels, row)
  set title sprintf('(%c) compressed, jammed', row == 1 ? 97 : 99)
  if (kc >= 0) {
    plot f using 'x':(ofq('compressed', kc, q, 'mean')):(nobar(ofq('compressed', kc, q, 'ci'))) with yerrorlines lt 1 title label(f, 'compressed', kc)
  } else {
    @EMPTY
  }
  set title sprintf('(%c) tapped', row == 1 ? 98 : 100)
  plot for [w in KT] f using 'x':(ofq('tapped', int(w), q, 'mean')):(nobar(ofq('tapped', int(w), q, 'ci'))) with yerrorlines lt int(w)+1 title label(f, 'tapped', int(w))
}
set logscale y; set ylabel 'polygons per packing'; set key top right
set title '(e) compressed, jammed: polygons'
if (kc >= 0) {
  plot for [s=3:7] f using 'x':(ofq('compressed', kc, sprintf('n%d', s), 'mean')):(nobar(ofq('compressed', kc, sprintf('n%d', s), 'ci'))) with yerrorlines lt s-2 title sprintf('%d sides', s)
} else {
  @EMPTY
  set logscale y
}
set title '(f) tapped: polygons, '.label(f, 'tapped', kt)
plot for [s=3:7] f using 'x':(ofq('tapped', kt, sprintf('n%d', s), 'mean')):(nobar(ofq('tapped', kt, sprintf('n%d', s), 'ci'))) with yerrorlines lt s-2 title sprintf('%d sides', s)
unset multiplot
