# Beyond the paper: trace of the force moment tensor in the force slab, against Gamma and phi.
# netan stores Sigma with the tension-positive sign (negative under compression): plotted as -Tr.
W = 1200; H = 500; @TERM
set multiplot layout 1,2 title 'Force moment tensor: −Tr Σ in the force slab (10 d high, 10 d above the floor); 95% CI'
set ylabel '−Tr Σ [m g d]'
q = 'sigma_trace'; sgn = -1
set title '(a) against Γ'; @VSGAMMA
set title '(b) against φ; arrows: increasing Γ'; @VSPHI
unset multiplot
