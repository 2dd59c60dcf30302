# Kelly's five-link planar biped (OptimTraj's teaching benchmark) with RABBIT's parameters
# (Westervelt, Grizzle and Koditschek 2003, as OptimTraj's getPhysicalParameters gives them):
# tibia 3.2 kg, 0.4 m, 0.93 kg m^2; femur 6.8 kg, 0.4 m, 1.08 kg m^2; torso 20 kg, 0.625 m,
# 2.22 kg m^2 (inertias about the centres of mass), centres of mass 0.128, 0.163 and 0.2 m from
# the joint nearer the hip. Here a tree on a floating base at the hip (docs/models.md): two
# massless slides and the torso's pitch, each leg's femur hanging from the torso (its hip motor
# acts between the two), a point foot at each tibia's end. It walks: one gait cycle of 1 m in
# 1.6 s on level ground (problem.periodic: the state at the end is the state at the start, 1 m
# further on), its torso upright (|pitch| <= 0.3 rad) and its hip at most 0.1 m below the
# start's. The ground is four times the spec's stiffness (contact.kappa 4e4 N/m: a 40 kg robot
# on one foot sinks 1 cm, not 4): auto's relaxed first stages soften it eightfold, and at the
# spec's value they sank the biped 32 cm, deeper than its hip's bound allows, so the chain failed
# and its rescue took 13 000 iterations (docs/models.md has both measurements).
#   stride solve examples/five-link-biped.yaml --strategy auto --out out/biped
problem:
  model:
    joints:
      - {coordinate: x, type: prismatic, axis: [1, 0], offset: [0, 0.8], actuated: false}
      - {coordinate: y, type: prismatic, axis: [0, 1], actuated: false}
      - {coordinate: pitch, type: revolute, angle_offset: 1.5707963267948966, actuated: false}
      - {coordinate: hip_a, type: revolute, angle_offset: 3.141592653589793, parent: torso}
      - {coordinate: knee_a, type: revolute, offset: [0.4, 0]}
      - {coordinate: hip_b, type: revolute, angle_offset: 3.141592653589793, parent: torso}
      - {coordinate: knee_b, type: revolute, offset: [0.4, 0], parent: femur_b}
    links:
      - {name: slide_x, mass: 0, length: 0}
      - {name: slide_y, mass: 0, length: 0}
      - {name: torso, mass: 20, length: 0.625, com: [0.2, 0], inertia: 2.22}
      - {name: femur_a, mass: 6.8, length: 0.4, com: [0.163, 0], inertia: 1.08}
      - {name: tibia_a, mass: 3.2, length: 0.4, com: [0.128, 0], inertia: 0.93}
      - {name: femur_b, mass: 6.8, length: 0.4, com: [0.163, 0], inertia: 1.08}
      - {name: tibia_b, mass: 3.2, length: 0.4, com: [0.128, 0], inertia: 0.93}
    contacts:
      - {name: foot_a, link: 4, point: [0.4, 0]}
      - {name: foot_b, link: 6, point: [0.4, 0]}
  N: 40
  T: 1.6
  distance: 1.0
  slope: 0.0
  travel_joint: 0
  q_initial: [0, -0.027, 0, 0.25, 0, -0.25, 0]
  q_lower: [-.inf, -0.1, -0.3, -1.5, -2.5, -1.5, -2.5]
  q_upper: [.inf, .inf, 0.3, 1.5, 0, 1.5, 0]
  u_max: [200, 200, 200, 200]
  periodic: true
  contact: {kappa: 40000}
