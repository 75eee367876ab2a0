# The quadruped, held 4.9 cm above its standing height, falls for 0.1 s (0.5 g t² = 4.9 cm), touches
# down on four feet (an impulse knot where the contacts are made) and must come to rest standing.
robot: {urdf: ../robots/quadruped.urdf, srdf: ../robots/quadruped.srdf, root: free}
horizon: {knots: 50, dt: 0.01, integrator: euler}
initial_state:
  q: [0, 0, 0.3088, 0, 0, 0, 1,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4,  0, 0.7, -1.4]
  v: zero
phases:
  - {knots: 9, dynamics: free}
  # The last knot before touch-down: the feet arrive moving straight down, so that the impulse
  # that stops them is vertical (inside the cone) rather than one that would need the floor to
  # grip a sideways foot.
  - knots: 1
    dynamics: free
    costs:
      - {type: frame_velocity, frame: FL_FOOT, reference: [0, 0, 0, 0, 0, 0], weights: [1, 1, 0, 0, 0, 0], frame_ref: local_world_aligned, weight: 1000.0, stage: running}
      - {type: frame_velocity, frame: FR_FOOT, reference: [0, 0, 0, 0, 0, 0], weights: [1, 1, 0, 0, 0, 0], frame_ref: local_world_aligned, weight: 1000.0, stage: running}
      - {type: frame_velocity, frame: HL_FOOT, reference: [0, 0, 0, 0, 0, 0], weights: [1, 1, 0, 0, 0, 0], frame_ref: local_world_aligned, weight: 1000.0, stage: running}
      - {type: frame_velocity, frame: HR_FOOT, reference: [0, 0, 0, 0, 0, 0], weights: [1, 1, 0, 0, 0, 0], frame_ref: local_world_aligned, weight: 1000.0, stage: running}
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
    # The feet's forces — and the touch-down impulses, which these costs also hold — stay
    # unilateral and inside the friction cone of μ = 0.7 (rubber feet on a floor; the barrier
    # costs only a violation of the 8-facet pyramid inscribed in the cone). Without them the
    # first stance knot had front-foot forces like [40.0, 2.6, 3.3] N, far outside any cone, and
    # the impulses 1.7 times their normal part sideways.
    costs:
      - {type: friction_cone, frame: FL_FOOT, mu: 0.7, facets: 8, weight: 1000.0, stage: running}
      - {type: friction_cone, frame: FR_FOOT, mu: 0.7, facets: 8, weight: 1000.0, stage: running}
      - {type: friction_cone, frame: HL_FOOT, mu: 0.7, facets: 8, weight: 1000.0, stage: running}
      - {type: friction_cone, frame: HR_FOOT, mu: 0.7, facets: 8, weight: 1000.0, stage: running}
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
