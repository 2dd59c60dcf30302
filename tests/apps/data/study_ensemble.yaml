# The grid of the ensemble report fixture (tests/apps/data/study_ensemble): two slopes, the single
# stage, auto and one two-stage cell each, 4 instances per cell.
base: {N: 16}
slopes: [0.05, 0.1]
auto: true
N1: [8]
kappa_factor: [0.5]
vhat_factor: [2]
ensemble: 4
