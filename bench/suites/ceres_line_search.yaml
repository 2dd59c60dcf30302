# Ceres's two minimisers on the augmented Lagrangian's subproblems (issue N): Levenberg-Marquardt
# (the default) against L-BFGS with a Wolfe line search (solver.ceres.minimizer = line_search),
# single solves and auto, on the PRR and the walker at N = 20 and 40 from the naive guess.
#   stride compare --suite bench/suites/ceres_line_search.yaml --out out/ceres-line-search
# Results: bench/results/cpp_compare_ceres_line_search/.
models:
  prr: {}
  walker: {config: ../../examples/heel-toe-walker.yaml}
N: [20, 40]
starts: [naive]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.slope}
solvers:
  - ceres
  - {name: ceres-line-search, backend: ceres, options: {minimizer: line_search}}
  - {name: ceres-auto, backend: ceres, strategy: auto}
  - {name: ceres-line-search-auto, backend: ceres, strategy: auto, options: {minimizer: line_search}}
time_limit: 120
