# Fig. 4: polygon populations (3..7 sides) of the contact network against Gamma and against phi.
W = 1800; H = 800; @TERM
set multiplot layout 2,5 title 'Fig. 4: polygons of the contact network per packing against Γ (a-e) and φ (f-j); arrows: increasing Γ; 95% CI'
names = 'triangles squares pentagons hexagons heptagons'
do for [i=3:7] { q = sprintf('n%d', i); set ylabel 'number of '.word(names, i - 2); set title sprintf('(%c) %d sides', 94 + i, i); @VSGAMMA }
do for [i=3:7] { q = sprintf('n%d', i); set ylabel 'number of '.word(names, i - 2); set title sprintf('(%c) %d sides', 99 + i, i); @VSPHI }
unset multiplot
