# Gym's hopper (examples/hopper.xml, read as MJCF) travels 1 m on level ground in 2 s and stops:
# its base's x is the travelling coordinate; its height, pitch and joints are free at the end.
#   stride solve examples/hopper.yaml --strategy auto --out out/hopper
problem:
  model: {mjcf: hopper.xml}
  N: 40
  T: 2.0
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  q_initial: [0, -0.04, 0, 0, 0, 0]
  q_final_tolerance: [0, 0.05, 0.1, .inf, .inf, .inf]
  qd_final_tolerance: [0.05, .inf, .inf, .inf, .inf, .inf]
