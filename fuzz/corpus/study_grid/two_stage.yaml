base: {N: 16}
N1: [8]
kappa_factor: [1, 0.5]
vhat_factor: [2]
