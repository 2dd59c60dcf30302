# Gym's walker2d (examples/walker2d.xml, read as MJCF: a tree, two legs from the torso) walks:
# one gait cycle of 1 m in 1.6 s on level ground (problem.periodic: the state at the end is
# the state at the start, 1 m further on). The torso stays upright (|pitch| <= 0.3 rad, its
# height at most 0.3 m below the start's); the legs keep the file's ranges.
#   stride solve examples/walker2d.yaml --strategy auto --out out/walker2d
problem:
  model: {mjcf: walker2d.xml}
  N: 40
  T: 1.6
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  periodic: true
  q_initial: [0, -0.04, 0, 0, 0, 0, 0, 0, 0]
  q_lower: [-.inf, -0.3, -0.3, -2.6179938779914944, -2.6179938779914944, -0.7853981633974483,
            -2.6179938779914944, -2.6179938779914944, -0.7853981633974483]
  q_upper: [.inf, .inf, 0.3, 0, 0, 0.7853981633974483, 0, 0, 0.7853981633974483]
