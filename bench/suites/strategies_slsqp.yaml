# SLSQP's auto with more time (issue N): the naive problems of strategies.yaml on which
# slsqp-auto ran out of its 180 s there (prr and the walker at N = 40), 900 s of CPU for the
# whole strategy (every stage included). Why: SLSQP is dense, O(n^3) an iteration, and through
# auto at N = 40 it needs several minutes; at 180 s its verdict there is the budget's, not the
# method's.
#   stride compare --suite bench/suites/strategies_slsqp.yaml --out out/strategies-slsqp
# Results: bench/results/cpp_compare_strategies_slsqp/.
models:
  prr: {}
  walker: {config: ../../examples/heel-toe-walker.yaml}
N: [40]
starts: [naive]
ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}
solvers:
  - {name: slsqp-auto, backend: slsqp, strategy: auto}
time_limit: 900
