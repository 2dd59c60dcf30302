# A second held-out set for the strategies-on-every-backend matrix (issue N), written after
# auto's gentler-ground resort was made on strategies_heldout.yaml's steep PRR, so that the
# resort is judged on problems it was not made on: the PRR steeper than any slope tried (pi/12)
# and between them (pi/20), the heel-toe walker on a steeper slope (pi/20), grid sizes not used
# elsewhere (12, 25).
#   stride compare --suite bench/suites/strategies_heldout2.yaml --out out/strategies-heldout2
# Results: bench/results/cpp_compare_strategies_heldout2/.
models:
  prr_pi12: {set: [problem.slope=0.2617993877991494]}
  prr_pi20: {set: [problem.slope=0.15707963267948966]}
  walker_pi20:
    config: ../../examples/heel-toe-walker.yaml
    set: [problem.slope=0.15707963267948966]
N: [12, 25]
starts: [naive]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.slope}
solvers:
  - ipopt
  - {name: ipopt-auto, backend: ipopt, strategy: auto}
  - ceres
  - {name: ceres-auto, backend: ceres, strategy: auto}
  - slsqp
  - {name: slsqp-auto, backend: slsqp, strategy: auto}
time_limit: 180
