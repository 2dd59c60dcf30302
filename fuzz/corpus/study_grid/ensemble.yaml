base: {N: 20}
slopes: [0.1]
auto: true
ensemble: {instances: 3, scale: 1e-10, parameter: problem.contact.kappa}
