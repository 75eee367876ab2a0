# The planar hopper squats and rises on one foot (lesson 08, "single and hierarchical formulations"):
# 40 knots of 20 ms, RK4, the foot point `foot_contact` on the ground throughout; at knot 20 the
# torso is pulled to (0.05, 0.85) m, and the last state returns to the start posture. The same file
# is solved in both formulations (the lesson's `formulation` parameter):
#   hierarchical: the contact KKT dynamics in every knot (the foot's acceleration is zero by
#                 construction, the forces come out of Gauss's principle);
#   single:       the forces are controls, u = [u_τ; λ], the dynamics are the free dynamics plus
#                 J_cᵀ λ, and the foot is held at its initial position, at the position level, by
#                 an augmented Lagrangian (single: keys).
# No Baumgarte gains: the hierarchical knots then hold the foot only by their accelerations, and
# RK4 keeps its drift below 0.1 mm (euler lets it slide 7 mm; the lesson text says so).
robot: {urdf: ../../assets/robots/planar_hopper.urdf, srdf: ../../assets/robots/planar_hopper.srdf, root: planar}
horizon: {knots: 40, dt: 0.02, integrator: rk4}
initial_state: {q: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669], v: zero}
formulation: hierarchical
single: {penalty: 1000.0, growth: 10.0, tolerance: 1.0e-4, rounds: 30, force_weight: 0.0}
phases:
  - knots: 20
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: contact_force, frame: foot_contact, reference: [0, 76.518], weight: 0.01, stage: running}
  - knots: 1
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar}]
    costs:
      - {type: frame_translation, frame: torso, target: [0.05, 0, 0.85], weights: [1, 0, 1], weight: 100000.0, stage: running}
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: contact_force, frame: foot_contact, reference: [0, 76.518], weight: 0.01, stage: running}
  - knots: 19
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: contact_force, frame: foot_contact, reference: [0, 76.518], weight: 0.01, stage: running}
costs:
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [10, 10, 100, 1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
  - {type: joint_limits, weight: 100000.0, stage: running}
  - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 100000.0, stage: running}
  - {type: state, reference: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669, 0, 0, 0, 0, 0, 0], weights: [10, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 500, initial_guess: quasi_static, stop: 1.0e-8}
box2d: {mu: 0.8}
output: {frames: [foot_contact, torso]}
