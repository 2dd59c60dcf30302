slopes: [.nan, 2]
N1: [1e9]
kappa_factor: [-1]
vhat_factor: [0]
