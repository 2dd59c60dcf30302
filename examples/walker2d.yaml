# Gym's walker2d (examples/walker2d.xml, read as MJCF: a tree, two legs from the torso) travels
# 1 m on level ground in 2 s and stops: its base's x travels; its height and pitch end within a
# box; the joints are free at the end.
#   stride solve examples/walker2d.yaml --strategy auto --out out/walker2d
problem:
  model: {mjcf: walker2d.xml}
  N: 40
  T: 2.0
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  q_initial: [0, -0.04, 0, 0, 0, 0, 0, 0, 0]
  q_final_tolerance: [0, 0.05, 0.1, .inf, .inf, .inf, .inf, .inf, .inf]
  qd_final_tolerance: [0.05, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
