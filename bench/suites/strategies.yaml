# The strategies on every backend (issue N): the ready suite's naive problems (three models at
# N = 10, 20, 40, four instances each) solved by each backend alone, as a single solve and
# through each strategy, every stage on the entrant's own backend.
#   stride compare --suite bench/suites/strategies.yaml --out out/strategies
# Results: bench/results/cpp_compare_strategies/. The held-out set: strategies_heldout.yaml.
models:
  prr: {}
  walker: {config: ../../examples/heel-toe-walker.yaml}
  cart:
    config: ../../examples/cart-double-pendulum.yaml
    ensemble: {parameter: problem.distance}
N: [10, 20, 40]
starts: [naive]
ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}
# continuation: kappa/8 (8 vhat), then kappa/2 (2 vhat) on the target's grid, then the target
# (the spec's contact: kappa 1e4, vhat 5e-3, which every model here keeps).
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
