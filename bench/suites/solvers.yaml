# The solver comparison's ready suite (issue J): five models at three grid sizes, every kind
# of start, four instances of each (the ensemble parameter moved by k 1e-12), five solvers; the
# hopper and the biped (issue Q) are gait cycles (bench/suites/gaits.yaml runs them alone).
#   stride compare --suite bench/suites/solvers.yaml --out out/compare
# Results: bench/results/cpp_compare_suite/ (compare.md, profile.png, convergence.png).
models:
  prr: {}                                                      # the spec's problem
  walker:
    config: ../../examples/heel-toe-walker.yaml                # a YAML-only four-joint leg
  cart:
    config: ../../examples/cart-double-pendulum.yaml           # on flat ground: no slope to move
    ensemble: {parameter: problem.distance}
    # Its tip never presses the ground at the optimum, so kappa/2 does not move it (near_kappa
    # would start at the solution): 5 % more gravity instead.
    starts: [naive, relaxed, near_gravity, near_coarse, near_distance, near_T]
  hopper:
    config: ../../examples/hopper.yaml                         # Gym's, from MJCF: a hop cycle
    ensemble: {parameter: problem.distance}                    # on level ground
  biped:
    config: ../../examples/five-link-biped.yaml                # a tree: a walking cycle
    ensemble: {parameter: problem.distance}
N: [10, 20, 40]
starts: [naive, relaxed, near_kappa, near_coarse, near_distance, near_T]
ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}
solvers: [ipopt, ipopt-mumps, ipopt-lbfgs, slsqp, ceres]
time_limit: 180
