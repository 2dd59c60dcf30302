# The paper's problem (N = 200, pi/30) on eight instances (the slope moved by k 1e-12) through
# every strategy on Ipopt and on Ceres (issue N). SLSQP is left out: dense, at n = 2211 one of
# its iterations costs seconds (docs/experiments.md, the strategies on every backend).
#   stride compare --suite bench/suites/paper_strategies.yaml --out out/paper-strategies
# Results: bench/results/cpp_compare_paper_strategies/.
models:
  prr: {}
N: [200]
starts: [naive]
ensemble: {instances: 8, scale: 1e-12, parameter: problem.slope}
solvers:
  - ipopt
  - {name: ipopt-two-stage, backend: ipopt, strategy: two-stage}
  - {name: ipopt-continuation, backend: ipopt, strategy: {type: continuation, stages: [{contact: {kappa: 1250, vhat: 0.04}}, {contact: {kappa: 5000, vhat: 0.01}}]}}
  - {name: ipopt-auto, backend: ipopt, strategy: auto}
  - ceres
  - {name: ceres-two-stage, backend: ceres, strategy: two-stage}
  - {name: ceres-continuation, backend: ceres, strategy: {type: continuation, stages: [{contact: {kappa: 1250, vhat: 0.04}}, {contact: {kappa: 5000, vhat: 0.01}}]}}
  - {name: ceres-auto, backend: ceres, strategy: auto}
time_limit: 600
