# The ready suite (solvers.yaml) through the SLSQP and Ceres adapters as they were before
# issue J (slsqp-plain, ceres-plain): the "before" of its before/after table.
#   stride compare --suite bench/suites/solvers_plain.yaml --out out/compare-plain
models:
  prr: {}
  walker:
    config: ../../examples/heel-toe-walker.yaml
  cart:
    config: ../../examples/cart-double-pendulum.yaml
    ensemble: {parameter: problem.distance}
N: [10, 20, 40]
starts: [naive, relaxed, near_kappa, near_coarse, near_distance, near_T]
ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}
solvers: [slsqp-plain, ceres-plain]
time_limit: 180
