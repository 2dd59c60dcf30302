# The held-out set of the strategies-on-every-backend matrix (issue N), never tuned on: other
# slopes, another travel, other grid sizes, the same entrants as strategies.yaml.
#   stride compare --suite bench/suites/strategies_heldout.yaml --out out/strategies-heldout
# Results: bench/results/cpp_compare_strategies_heldout/.
models:
  prr_steep: {set: [problem.slope=0.20943951023931953]}     # pi/15
  prr_gentle: {set: [problem.slope=0.05235987755982988]}    # pi/60
  walker_short:
    config: ../../examples/heel-toe-walker.yaml
    set: [problem.distance=1.5]
  cart_far:
    config: ../../examples/cart-double-pendulum.yaml
    set: [problem.distance=1.5]
    ensemble: {parameter: problem.distance}
N: [8, 15, 30]
starts: [naive]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.slope}
solvers:
  - ipopt
  - {name: ipopt-two-stage, backend: ipopt, strategy: two-stage}
  - {name: ipopt-continuation, backend: ipopt, strategy: {type: continuation, stages: [{contact: {kappa: 1250, vhat: 0.04}}, {contact: {kappa: 5000, vhat: 0.01}}]}}
  - {name: ipopt-auto, backend: ipopt, strategy: auto}
  - ceres
  - {name: ceres-two-stage, backend: ceres, strategy: two-stage}
  - {name: ceres-continuation, backend: ceres, strategy: {type: continuation, stages: [{contact: {kappa: 1250, vhat: 0.04}}, {contact: {kappa: 5000, vhat: 0.01}}]}}
  - {name: ceres-auto, backend: ceres, strategy: auto}
  - slsqp
  - {name: slsqp-two-stage, backend: slsqp, strategy: two-stage}
  - {name: slsqp-continuation, backend: slsqp, strategy: {type: continuation, stages: [{contact: {kappa: 1250, vhat: 0.04}}, {contact: {kappa: 5000, vhat: 0.01}}]}}
  - {name: slsqp-auto, backend: slsqp, strategy: auto}
time_limit: 180
