# The transient: phi after every tap of the annealing chain and of every measurement run; the
# measurement runs are averaged after their transient (dashed line; the database's discard of
# the first measurement run, sql/phi_per_tap.sql).
W = 1300; H = 520; @TERM
f = data.'/phi_per_tap.csv'
KA = ks(f, 'anneal'); KT = ks(f, 'measurement')
gam(role, k) = system(sprintf("awk -F, '$1 == \"%s\" && $2 == %d { print $4; exit }' %s", role, k, f))
discard = int(system(sprintf("awk -F, '$1 == \"measurement\" { print $8; exit }' %s", f)))
set multiplot layout 1,2 title 'Packing fraction after every tap'
set xlabel 'taps since the annealing chain started'; set ylabel 'φ'
set title '(a) annealing chain (each stage from the end of the one before)'
# x from the same rows as y: rows of the other role must not widen the autoscaled x range.
plot for [w in KA] f using (of('anneal', int(w), 'x')):(of('anneal', int(w), 'phi')) with linespoints lt int(w)+1 pt 7 ps 0.5 title 'Γ = '.gam('anneal', int(w))
set title sprintf("(b) measurement runs from the anneal's end; averaged after tap %d", discard)
set xlabel 'tap'
set arrow 1 from discard, graph 0 to discard, graph 1 nohead dt 2 lc rgb '#444444'
plot for [w in KT] f using (of('measurement', int(w), 'x')):(of('measurement', int(w), 'phi')) with linespoints lt int(w)+1 pt 7 ps 0.5 title 'Γ = '.gam('measurement', int(w))
unset multiplot
