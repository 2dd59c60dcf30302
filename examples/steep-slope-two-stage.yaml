# The same robot on a slope twice as steep (pi/15), solved the paper's two-stage way: first a
# coarse, softer problem (N/2 intervals, kappa/2, 2 vhat), whose solution warm-starts the real
# one. On this slope the warm start pays most (docs/experiments.md).
#   stride solve examples/steep-slope-two-stage.yaml --out out/steep
problem:
  slope: 0.20943951023931953   # pi/15 rad
strategy:
  type: two-stage
  # stage1 defaults to N/2, kappa/2, 2 vhat; any problem key can be given here, e.g.
  # stage1: {N: 50, contact: {kappa: 2000}}
