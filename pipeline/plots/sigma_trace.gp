# Beyond the paper: trace of the force moment tensor in the force slab, against Gamma and phi.
# netan stores Sigma compression positive (docs/network.md): Tr Sigma > 0 for a loaded bed.
W = 1200; H = 500; @TERM
set multiplot layout 1,2 title 'Force moment tensor: Tr Σ in the force slab (10 d high, 10 d above the floor); 95% CI'
set ylabel 'Tr Σ [m g d]'
q = 'sigma_trace'
set title '(a) against Γ'; @VSGAMMA
set title '(b) against φ; arrows: increasing Γ'; @VSPHI
unset multiplot
