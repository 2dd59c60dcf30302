# Issue K's measure of stride's zero-pivot tolerance under Ipopt: the single stage at the spec's
# three slopes, 4 instances each (the slope times 1 + k 1e-12), one grid size and tolerance per
# run (bench/zero_pivot.sh runs them all; bench/zero_pivot_table.py makes the table).
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]
reference: true
ensemble: 4
