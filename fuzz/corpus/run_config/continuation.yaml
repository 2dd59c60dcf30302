problem:
  N: 30
strategy:
  type: continuation
  warm_start_mode: primal
  stages:
    - {N: 10, contact: {kappa: 2500, vhat: 0.02}}
    - {N: 20}
