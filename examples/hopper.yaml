# Gym's hopper (examples/hopper.xml, read as MJCF) hops: one gait cycle of 1 m in 1 s on level
# ground (problem.periodic: the state at the end is the state at the start, 1 m further on).
# The torso keeps within Gym's healthy range (height above 0.7 m: rootz >= -0.55; |pitch| <=
# 0.2 rad); the leg's joints keep the file's ranges. Nothing prescribes a flight phase: the
# optimizer finds one (docs/models.md).
#   stride solve examples/hopper.yaml --strategy auto --out out/hopper
problem:
  model: {mjcf: hopper.xml}
  N: 40
  T: 1.0
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  periodic: true
  q_initial: [0, -0.04, 0, 0, 0, 0]
  q_lower: [-.inf, -0.55, -0.2, -2.6179938779914944, -2.6179938779914944, -0.7853981633974483]
  q_upper: [.inf, .inf, 0.2, 0, 0, 0.7853981633974483]
