# The paper's reference problem (docs/problem.md): the PRR robot travels 3 m up a pi/30 slope
# and stops, in 6 s, pushing only with its foot. These are the defaults, written out; any key
# left out keeps its default (docs/config.md lists them all).
#   stride solve examples/reference.yaml --out out/reference
problem:
  model: prr
  N: 200            # collocation intervals
  T: 6.0            # s
  slope: 0.10471975511965977   # pi/30 rad
  distance: 3.0     # m, along the track (coordinate 0, the carriage)
  contact: {f0: 20, kappa: 1.0e4, mu: 1.0, vhat: 5.0e-3}
solver:
  backend: ipopt
strategy:
  type: single
