# Planar hopper hop with take-off, flight and landing (lesson 07): hopper_hop.yaml's push-off
# (0.35 s on foot_contact) and flight through the apex knot 44 (torso pulled towards the lesson's
# 'apex_height', 1.05 m, 3e5), then 10 more knots of flight down, an impulse knot at touch-down
# (running knot 55 of the 86), a one-knot contact phase whose foot-height cost (1e7) puts the sole on z = 0
# there (a contact phase holds the foot wherever it first touches: the cost decides where), and
# 29 knots of standing. friction_cone (mu 0.8) on every contact knot and on the touch-down impulse;
# torque limits by box-fddp (60 / 60 / 20 N·m), joint limits by a barrier.
#
# Result (`build/bin/sandbox solve assets/problems/hopper_hop_land.yaml --box2d`): converged in 17
# box-fddp iterations; apex 1.034 m; every contact force and the landing impulse inside the cone;
# Box2D (closed loop) within 0.018 rad and 2.3 mm.
robot: {urdf: ../robots/planar_hopper.urdf, srdf: ../robots/planar_hopper.srdf, root: planar}
horizon: {knots: 85, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3], v: zero}
phases:
  - knots: 35
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: contact_force, frame: foot_contact, reference: [0, 76.518], weight: 0.01, stage: running}
      - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 100000.0, stage: running}
  - {knots: 9, dynamics: free}
  - knots: 1
    dynamics: free
    costs:
      - {type: frame_translation, frame: torso, target: [0, 0, 1.05], weights: [1, 0, 1], weight: 300000.0, stage: running}
  - {knots: 10, dynamics: free}
  - knots: 1
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: frame_translation, frame: foot_contact, target: [0, 0, 0], weights: [0, 0, 1], weight: 1.0e7, stage: running}
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
  - knots: 29
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 100000.0, stage: running}
costs:
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [10, 0, 100, 1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
  - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 1000.0, stage: running}
  - {type: joint_limits, weight: 100000.0, stage: running}
  - {type: torque_limits, weight: 1000.0, stage: running}
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [10, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 10.0, stage: terminal}
solver: {name: box-fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-6}
output: {frames: [foot_contact, torso]}
