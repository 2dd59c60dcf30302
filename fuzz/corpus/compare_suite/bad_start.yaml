models: {prr: {}}
N: [6]
starts: [warm]
solvers: [ipopt]
