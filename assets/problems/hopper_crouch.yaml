# Planar hopper crouching fast: from standing still on one point (hopper_stand.yaml's balanced
# posture) the torso must be 0.85 m high (11 cm lower) at knot 10, i.e. after 0.1 s (lesson 07).
# Falling 11 cm in 0.1 s takes more than g: the foot would have to pull the robot down. Our contact
# dynamics are bilateral (J_c v̇ + J̇_c v = 0 holds whatever the sign of λ), so without a cost the
# plan pulls on the ground; the friction_cone costs (barriers, mu 0.8: f_z ≥ 0 and |f_x| ≤ 0.8 f_z,
# weight = the lesson's 'cone_weight') keep λ unilateral and the plan within what a floor can do.
#
# Result (`build/bin/sandbox solve assets/problems/hopper_crouch.yaml --box2d`), cone weight 1000:
# converged in 194 fddp iterations, cone violation below 1e-3 N; Box2D (closed loop) within
# 7.6e-3 rad. Cone weight 0: converged in 5 iterations, f_z = -472 N at knot 0; in Box2D, whose
# contact only pushes, the foot lets go: 1.2 rad of deviation.
robot: {urdf: ../robots/planar_hopper.urdf, srdf: ../robots/planar_hopper.srdf, root: planar}
horizon: {knots: 40, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669], v: zero}
phases:
  - knots: 10
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
  - knots: 1
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: frame_translation, frame: torso, target: [0, 0, 0.85], weights: [1, 0, 1], weight: 100000.0, stage: running}
  - knots: 29
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
costs:
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [0, 0, 100, 1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], weight: 1.0, stage: running}
  - {type: control, weight: 1.0e-4, stage: running}
  - {type: com_position, target: [0.014329, 0, 0.5], weights: [1, 0, 0], weight: 10000.0, stage: running}
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [0, 0, 100, 1, 1, 1, 10, 10, 10, 10, 10, 10], weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-9}
output: {frames: [foot_contact, torso]}
