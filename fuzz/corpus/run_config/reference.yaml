problem:
  N: 40
  slope: 0.1047
  contact: {f0: 100, kappa: 10000, mu: 0.5, vhat: 0.005}
solver:
  backend: ipopt
  ipopt: {max_iter: 100, mu_strategy: adaptive}
