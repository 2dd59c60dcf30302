# Issue I's ensembles at the spec's three slopes (pi/60, pi/30, pi/15): the single stage, the
# paper's two-stage choice for Tables 5-6 (N' = N/2, kappa/2, 2 vhat) and `--strategy auto`,
# 16 instances each (the slope times 1 + k 1e-12, k = 0..15).
# Run: stride study --grid bench/grids/spec_slopes.yaml --jobs 2 --out DIR   (~10 min)
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]
reference: true
auto: true
N1: [100]
kappa_factor: [0.5]
vhat_factor: [2]
ensemble: 16
