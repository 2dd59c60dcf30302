# The suite of the run in this folder (run from /tmp/p40.yaml): the PRR N = 40 #0 and #1 through slsqp-auto, 900 s, binary of 47ce6ec (with the gentler ground), alone on the VM
models:
  prr: {}
N: [40]
starts: [naive]
ensemble: {instances: 2, scale: 1e-12, parameter: problem.slope}
solvers:
  - {name: slsqp-auto, backend: slsqp, strategy: auto}
time_limit: 900
