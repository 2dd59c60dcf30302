# Another built-in model: an actuated cart carrying an unactuated double pendulum whose tip
# touches the ground. The cart travels 1 m in 4 s and stops.
#   stride solve examples/cart-double-pendulum.yaml --out out/cart
problem:
  model: cart_double_pendulum
  N: 100
  T: 4.0
  slope: 0.0
  distance: 1.0
  q_initial: [0, 0.2, -0.3]
  q_lower: [-.inf, -3.0, -3.0]
  q_upper: [.inf, 3.0, 3.0]
  u_max: [40]
