# Q's gait cycles in the solver comparison: Gym's hopper (from MJCF) and the five-link biped (a
# tree), the two models the ready suite (solvers.yaml) gained, at N = 20 and 40, from the naive
# guess, a relaxed start and a near one, two instances each (the travel moved by k 1e-12:
# level ground has no slope to move), on Ipopt (stride's LDLT and MUMPS), SLSQP and Ceres, and
# Ipopt by auto (the strategy that finds these cycles from the naive guess).
#   stride compare --suite bench/suites/gaits.yaml --out out/compare-gaits
# Results: bench/results/cpp_compare_gaits/.
models:
  hopper:
    config: ../../examples/hopper.yaml
  biped:
    config: ../../examples/five-link-biped.yaml
N: [20, 40]
starts: [naive, relaxed, near_kappa]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.distance}
solvers: [ipopt, ipopt-mumps, slsqp, ceres, {name: ipopt-auto, backend: ipopt, strategy: auto}]
time_limit: 60
