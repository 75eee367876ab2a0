# Lesson 10, step 2: the quadruped on its four feet (3d point contacts, μ = 0.7) moves its centre
# of mass 6 cm forward and 6 cm to the left in 0.6 s and holds it there: over the triangle of the
# front feet and the hind-left foot, so that the hind-right foot could lift (lesson 11). The base is
# a free flyer again (unactuated): only the contact forces can move the centre of mass.
robot: {urdf: ../../assets/robots/quadruped.urdf, srdf: ../../assets/robots/quadruped.srdf, root: free}
horizon: {knots: 80, dt: 0.01, integrator: euler}
initial_state:
  q: [0, 0, 0.2597495, 0, 0, 0, 1,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4]
  v: zero
phases:
  - knots: 80
    dynamics: contact
    # kd = 50 /s damps the contact velocity that semi-implicit Euler lets creep in
    contacts: [{frame: FL_FOOT, type: 3d, gains: [0, 50]}, {frame: FR_FOOT, type: 3d, gains: [0, 50]},
               {frame: HL_FOOT, type: 3d, gains: [0, 50]}, {frame: HR_FOOT, type: 3d, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: FL_FOOT, mu: 0.7, facets: 8, weight: 1000.0}
      - {type: friction_cone, frame: FR_FOOT, mu: 0.7, facets: 8, weight: 1000.0}
      - {type: friction_cone, frame: HL_FOOT, mu: 0.7, facets: 8, weight: 1000.0}
      - {type: friction_cone, frame: HR_FOOT, mu: 0.7, facets: 8, weight: 1000.0}
costs:
  - {type: state, reference: standing, weights: [0, 0, 1, 10, 10, 10,  1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,  1, 1, 1, 1, 1, 1,  1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-3}
  - {type: com_position, target: [0.044, 0.06, 0.224], weights: [1, 1, 0], weight: 1000.0}
  - {type: com_position, target: [0.044, 0.06, 0.224], weight: 10000.0, stage: terminal}
  - {type: com_velocity, weight: 100.0, stage: terminal}
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static, stop: 1.0e-6}
output: {frames: [FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT]}
