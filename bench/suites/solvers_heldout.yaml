# A held-out check of the SLSQP and Ceres adapters' settings (issue J): problems their settings
# were not tried on — other slopes, another travel, other grid sizes. Relaxed and near starts,
# two instances each, the tuned adapters beside the plain ones and Ipopt.
#   stride compare --suite bench/suites/solvers_heldout.yaml --out out/compare-heldout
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
N: [15, 30]
starts: [relaxed, near_kappa, near_coarse, near_distance, near_T]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.slope}
solvers: [ipopt, slsqp, ceres, slsqp-plain, ceres-plain]
time_limit: 180
