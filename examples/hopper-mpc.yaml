# Gym's hopper (examples/hopper.xml) driven by stride mpc: the travel-and-stop task (1 m in 2 s
# on level ground, stopping with the torso's height and pitch within a box), re-planned at
# 50 Hz on a 1 s horizon of 50 intervals, on a plant that is the model (or, with
# --set mpc.plant.mass_scale=1.2, 20 % heavier).
#   stride mpc examples/hopper-mpc.yaml --out out/hopper-mpc
# (A gait cycle, examples/hopper.yaml, is not a controller's task: stride mpc refuses
# problem.periodic.)
problem:
  model: {mjcf: hopper.xml}
  N: 40
  T: 2.0
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  q_initial: [0, -0.04, 0, 0, 0, 0]
  q_lower: [-.inf, -0.55, -0.2, -2.6179938779914944, -2.6179938779914944, -0.7853981633974483]
  q_upper: [.inf, .inf, 0.2, 0, 0, 0.7853981633974483]
  q_final_tolerance: [0, 0.05, 0.1, .inf, .inf, .inf]
  qd_final_tolerance: [0.05, .inf, .inf, .inf, .inf, .inf]
mpc:
  control_period: 0.02
  horizon: 1.0
  intervals: 50
  max_iterations: 3
  # The joint feedback at 5 rad/s, not the default 20: at 20 the thigh's gain (2663 Nm/rad
  # against 200 Nm) pins it at its limit for most of the task (docs/models.md).
  feedback: {frequency: 5}
