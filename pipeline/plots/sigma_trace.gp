# Beyond the paper: trace of the force moment tensor in the force slab, against Gamma and phi.
# Plotted as netan stores it (docs/network.md states the sign convention of Sigma).
W = 1200; H = 500; @TERM
set multiplot layout 1,2 title 'Force moment tensor: Tr Σ in the force slab (10 d high, 10 d above the floor); 95% CI'
set ylabel 'Tr Σ [m g d]'
q = 'sigma_trace'
set title '(a) against Γ'; @VSGAMMA
set title '(b) against φ; arrows: increasing Γ'; @VSPHI
unset multiplot
