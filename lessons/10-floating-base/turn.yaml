# Lesson 10, step 1: the quadruped's base turned by 170° in yaw, in the air. The base is actuated
# here (robot.actuation.unactuated: [] — a hand that holds the body and can push and twist it),
# so that what is at stake is only the geometry of the state: how far the final state is from the
# target. The terminal target writes the base's orientation as the quaternion
# (qx, qy, qz, qw) = (0, 0, −0.99619, −0.08716): a yaw of 170°, written with qw < 0 — the same
# rotation as (0, 0, 0.99619, 0.08716), since q and −q are one rotation (the double cover).
# `difference` of the terminal cost: tangent (x ⊖ x_ref, log₃ of the relative rotation) or naive
# (x − x_ref, the quaternion's four numbers subtracted).
robot:
  urdf: ../../assets/robots/quadruped.urdf
  srdf: ../../assets/robots/quadruped.srdf
  root: free
  actuation: {unactuated: []}
horizon: {knots: 100, dt: 0.01, integrator: rk4}
initial_state:
  q: [0, 0, 0.5, 0, 0, 0, 1,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4]
  v: zero
costs:
  # running: small controls, the legs near their posture, the velocities small (the base free)
  - {type: state, weights: [0, 0, 0, 0, 0, 0,  1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,  0.1, 0.1, 0.1, 0.1, 0.1, 0.1,  0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], weight: 1.0}
  - {type: control, weight: 1.0e-3}
  # terminal: at rest, turned by 170° (written with qw < 0)
  - type: state
    stage: terminal
    difference: tangent
    reference: [0, 0, 0.5, 0, 0, -0.9961947, -0.0871557,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,
                0, 0, 0, 0, 0, 0,  0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    weight: 1000.0
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static, stop: 1.0e-8}
output: {frames: [base_link]}
