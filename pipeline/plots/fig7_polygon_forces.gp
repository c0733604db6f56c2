# Fig. 7: mean normal force on a polygon's contacts against its size, relative to <F_n>, in the
# force region: tapped states (solid, legend by increasing Gamma) and compressed (dashed).
W = 850; H = 600; @TERM
f = data.'/polygon_forces.csv'
KT = ks(f, 'tapped'); KC = ks(f, 'compressed'); nt = words(KT)
set title 'Fig. 7: normal force in polygons against polygon size (95% CI allowing for correlated taps)'
set xlabel 'polygon size [sides]'; set ylabel '⟨F_n⟩ of the polygon''s contacts / ⟨F_n⟩'
set xrange [2.5:9.5]; set xtics 1; set key top left
# A sweep without compressed runs (COMPRESS_SEEDS empty) draws the tapped states alone.
if (strlen(KC) > 0) {
plot for [w in KT] f using 'x':(of('tapped', int(w), 'mean')):(nobar(of('tapped', int(w), 'ci'))) with yerrorlines lt int(w)+1 title label(f, 'tapped', int(w)), \
     for [w in KC] f using 'x':(of('compressed', int(w), 'mean')):(nobar(of('compressed', int(w), 'ci'))) with yerrorlines lt nt+int(w)+1 dt 2 title label(f, 'compressed', int(w))
} else {
plot for [w in KT] f using 'x':(of('tapped', int(w), 'mean')):(nobar(of('tapped', int(w), 'ci'))) with yerrorlines lt int(w)+1 title label(f, 'tapped', int(w))
}
