base: {N: 16}
slopes: [0.05, 0.1]
auto: true
reference: false
