# Issue K's check of `--strategy auto` off the grid sizes it was tuned on: the single stage and
# auto at the spec's three slopes, 4 instances each (the slope times 1 + k 1e-12), one grid size
# per run. Run for N = 10, 15, 20, 25, 30, 40, 60, 80:
#   stride study --grid bench/grids/small_n.yaml --set problem.N=$N --jobs 1 --out DIR/N$N
# and compare auto's rows with the single stage's (bench/small_n_auto.py DIR).
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]
reference: true
auto: true
ensemble: 4
