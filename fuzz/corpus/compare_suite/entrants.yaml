models:
  prr: {}
  steep: {set: [problem.slope=0.2], ensemble: {instances: 2}}
N: [6, 8]
starts: [naive, near_coarse, near_T]
ensemble: {instances: 3, scale: 1e-10}
solvers: [ipopt, slsqp-plain, {name: mine, backend: ceres, options: {rho_init: 100}}]
time_limit: 5
