# The quadruped, held 4.9 cm above its standing height, falls for 0.1 s (0.5 g t² = 4.9 cm), touches
# down on four feet (an impulse knot where the contacts are made) and must come to rest standing.
robot: {urdf: ../robots/quadruped.urdf, srdf: ../robots/quadruped.srdf, root: free}
horizon: {knots: 50, dt: 0.01, integrator: euler}
initial_state:
  q: [0, 0, 0.3088, 0, 0, 0, 1,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4]
  v: zero
phases:
  - {knots: 10, dynamics: free}
  - knots: 40
    dynamics: contact
    # kd = 50 /s damps the contact velocity that semi-implicit Euler lets creep in (without it
    # the feet slide and sink by ~0.15 mm per knot).
    contacts: [{frame: FL_FOOT, type: 3d, gains: [0, 50]}, {frame: FR_FOOT, type: 3d, gains: [0, 50]},
               {frame: HL_FOOT, type: 3d, gains: [0, 50]}, {frame: HR_FOOT, type: 3d, gains: [0, 50]}]
    impulse: auto
    # Nothing else says where the ground is: the feet's heights over the contact phase (where
    # they touched down, since the contacts hold them) are pulled to z = 0.015, the foot frames'
    # height when the foot spheres (r = 0.015) stand on z = 0.
    costs:
      - {type: frame_translation, frame: FL_FOOT, target: [0, 0, 0.015], weights: [0, 0, 1], weight: 30000.0, stage: running}
      - {type: frame_translation, frame: FR_FOOT, target: [0, 0, 0.015], weights: [0, 0, 1], weight: 30000.0, stage: running}
      - {type: frame_translation, frame: HL_FOOT, target: [0, 0, 0.015], weights: [0, 0, 1], weight: 30000.0, stage: running}
      - {type: frame_translation, frame: HR_FOOT, target: [0, 0, 0.015], weights: [0, 0, 1], weight: 30000.0, stage: running}
costs:
  - {type: state, reference: standing, weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
  - {type: state, reference: standing, weight: 100.0, stage: terminal}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static}
output: {frames: [FL_FOOT]}
