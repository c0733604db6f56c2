# The transient: phi after every tap of the annealing chain and of every measurement run; the
# measurement runs are averaged after the first `discard` taps (dashed line).
W = 1300; H = 520; @TERM
f = data.'/phi_per_tap.csv'
na = states(f, 'anneal'); nt = states(f, 'tapped')
set multiplot layout 1,2 title 'Packing fraction after every tap'
set xlabel 'taps since the annealing chain started'; set ylabel 'φ'
set title '(a) annealing chain (each stage from the end of the one before)'
gam(k) = system(sprintf("awk -F, '$1 == \"anneal\" && $2 == %d { print $4; exit }' %s", k, f))
plot for [k=0:na-1] f using 'x':(of('anneal', k, 'phi')) with linespoints lt k+1 pt 7 ps 0.5 title 'Γ = '.gam(k)
set title sprintf("(b) measurement runs from the anneal's end; averaged after tap %d", discard)
set xlabel 'tap'
set arrow 1 from discard, graph 0 to discard, graph 1 nohead dt 2 lc rgb '#444444'
tg(k) = system(sprintf("awk -F, '$1 == \"tapped\" && $2 == %d { print $4; exit }' %s", k, f))
plot for [k=0:nt-1] f using 'x':(of('tapped', k, 'phi')) with linespoints lt k+1 pt 7 ps 0.5 title 'Γ = '.tg(k)
unset multiplot
