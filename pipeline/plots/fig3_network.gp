# Fig. 3: <l>, D, <k> of the contact network against Gamma (a-c) and against phi (d-f).
W = 1500; H = 900; @TERM
set multiplot layout 2,3 title 'Fig. 3: contact network against Γ (a-c) and φ (d-f); arrows: increasing Γ; 95% CI'
names = 'mean_path diameter mean_degree'
ylabels = "'⟨l⟩ (mean shortest path) [edges]' 'D (diameter) [edges]' '⟨k⟩ (mean degree)'"
do for [i=1:3] { q = word(names, i); set ylabel word(ylabels, i); set title sprintf('(%c)', 96 + i); @VSGAMMA }
do for [i=1:3] { q = word(names, i); set ylabel word(ylabels, i); set title sprintf('(%c)', 99 + i); @VSPHI }
unset multiplot
