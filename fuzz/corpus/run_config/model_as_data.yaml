problem:
  model:
    base: {x: 0, y: 1.2, angle: 0}
    joints:
      - {coordinate: x, type: prismatic, axis: [1, 0], actuated: true}
      - {coordinate: th1, offset: [0, 0], actuated: false}
    links:
      - {name: cart, mass: 2, length: 0.2}
      - {name: pole, mass: 1, length: 0.5, com: [0.25, 0], inertia: 0.02}
    contacts:
      - {name: tip, link: 1, point: [0.5, 0]}
  q_initial: [0, -1.5]
