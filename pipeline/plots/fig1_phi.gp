# Fig. 1: steady-state packing fraction against tap intensity.
W = 800; H = 550; @TERM
set title 'Fig. 1: steady-state packing fraction φ against tap intensity Γ (95% CI)'
set ylabel 'φ (slab of height H/2 at the centre of mass)'
q = 'phi'; @VSGAMMA
