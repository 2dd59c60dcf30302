# A robot that is not built into stride, defined only here: the PRR's carriage and leg with a
# third actuated joint, an ankle, and a foot that touches the ground at two points, heel and
# toe. Joint i moves link i relative to link i-1; positions are in the parent's frame, centres
# of mass and contact points in the link's own frame (docs/config.md, problem.model.*).
# At q = (0, pi/4, -pi/2, pi/4) the foot is flat with heel and toe on the ground.
#   stride solve examples/heel-toe-walker.yaml --out out/walker
#   stride mpc examples/heel-toe-walker.yaml --out out/walker-mpc   (its mpc section below)
problem:
  model:
    joints:
      - {coordinate: x, type: prismatic, offset: [0, 0.565685424949238], actuated: false}
      - {coordinate: hip, type: revolute, angle_offset: -1.5707963267948966}
      - {coordinate: knee, type: revolute, offset: [0.4, 0]}
      - {coordinate: ankle, type: revolute, offset: [0.4, 0], angle_offset: 1.5707963267948966}
    links:
      - {name: carriage, mass: 5, length: 0}
      - {name: thigh, mass: 3, length: 0.4, com: [0.2, 0], inertia: 0.04}
      - {name: shank, mass: 2, length: 0.4, com: [0.2, 0], inertia: 0.0267}
      - {name: foot, mass: 0.5, length: 0.2, com: [0.04, 0], inertia: 0.002}
    contacts:
      - {name: heel, link: 3, point: [-0.05, 0]}
      - {name: toe, link: 3, point: [0.15, 0]}
  N: 100
  T: 6.0
  distance: 2.0
  q_initial: [0, 0.7853981633974483, -1.5707963267948966, 0.7853981633974483]
  q_lower: [-.inf, -1.5707963267948966, -3.0915926535897933, -1.2]
  q_upper: [.inf, 1.5707963267948966, 0, 1.2]
  u_max: [50, 50, 20]
# stride mpc: the settings the walker was measured with (docs/experiments.md, MPC): a 1.0 s
# horizon of 100 intervals and a real-time-iteration cap of 3 a step (caps of 5 and 8 met 2 of 4
# each: the walker's iterations cost 2.8 ms). With the defaults of issue O (the reference on the
# controller's grid, the final box on every coordinate, the joint feedback at 20 rad/s) it met 8
# of 8 runs by the task's whole criterion (`python3 bench/mpc_tables.py run BIN OUT walker`).
mpc:
  horizon: 1.0
  intervals: 100
  max_iterations: 3
