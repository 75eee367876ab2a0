# Planar hopper standing still on one point, the centre of its sole (lesson 06, Gauss's principle
# and the KKT matrix). The posture balances: hip -0.25331, knee 0.6, ankle -0.34669 rad (the foot
# flat), root z 0.963436306 m, so that the centre of mass (x = 0.014329 m) is right above
# foot_contact (x = 0.014329 m): a point contact holds no moment, so only that posture can stand.
# The contact (planar: x and z) has kd = 50 (velocity drift damped). Costs: friction_cone (mu 0.8,
# barrier), the centre of mass held above the foot (com_position x, 1e4; its target is the lesson's
# 'lean' parameter), the posture (state, root x free, pitch 100) and controls (1e-5: small, so that the solver does
# not trade posture for torque and sag; at 1e-3 the robot sinks and Σ f_z misses m g by 0.7 N).
# q = [x, z, cos θ, sin θ, hip, knee, ankle], v = [vx, vz, ω, hip, knee, ankle].
#
# Result (`build/bin/sandbox solve assets/problems/hopper_stand.yaml --box2d`): converged in 2
# fddp iterations; the contact force is (0, m g) = (0, 76.518) N at every knot within 0.01 N; Box2D
# (closed loop) keeps the joints within 1.1e-3 rad and its contact force within 2.5 N of ours.
robot: {urdf: ../robots/planar_hopper.urdf, srdf: ../robots/planar_hopper.srdf, root: planar}
horizon: {knots: 40, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669], v: zero}
phases:
  - knots: 40
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: com_position, target: [0.014329, 0, 0.5], weights: [1, 0, 0], weight: 10000.0, stage: running}
costs:
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [0, 1, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0, stage: running}
  - {type: control, weight: 1.0e-5, stage: running}
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [0, 1, 100, 1, 1, 1, 10, 10, 10, 10, 10, 10], weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static, stop: 1.0e-9}
output: {frames: [foot_contact, torso]}
