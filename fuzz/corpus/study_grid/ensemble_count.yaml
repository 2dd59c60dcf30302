slopes: [0.05, 0.1]
ensemble: 4
