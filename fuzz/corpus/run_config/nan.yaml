problem: {N: .nan, T: -.inf}
