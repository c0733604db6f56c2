# Fig. 7: mean normal force on a polygon's contacts against its size, relative to <F_n>, in the
# force region: tapped states (solid, legend by increasing Gamma) and compressed (dashed).
W = 850; H = 600; @TERM
f = data.'/polygon_forces.csv'
nt = states(f, 'tapped'); nc = states(f, 'compressed')
set title 'Fig. 7: normal force in polygons against polygon size (95% CI)'
set xlabel 'polygon size [sides]'; set ylabel '⟨F_n⟩ of the polygon''s contacts / ⟨F_n⟩'
set xrange [2.5:9.5]; set xtics 1; set key top left
plot for [k=0:nt-1] f using 'x':(of('tapped', k, 'mean')):(of('tapped', k, 'ci')) with yerrorlines lt k+1 title label(f, 'tapped', k), \
     for [k=0:nc-1] f using 'x':(of('compressed', k, 'mean')):(of('compressed', k, 'ci')) with yerrorlines lt nt+k+1 dt 2 title label(f, 'compressed', k)
