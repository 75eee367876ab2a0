# Lesson 11, step 2: the quadruped jumps forward: 30 knots on four feet, a flight of 15 knots (every
# foot swings: no contact, the body is ballistic), 30 knots on four feet after the landing impulse.
# Feet as in gait.yaml (3d point contacts, kd = 50 /s, Euler); cones (weight 100) on every stance
# foot and on the landing impulse (soft: impulse_weight); the centre of mass follows the feet and, in
# flight, their arc.
robot: {urdf: ../../assets/robots/quadruped.urdf, srdf: ../../assets/robots/quadruped.srdf, root: free}
horizon: {dt: 0.01, integrator: euler}
initial_state: {q: standing, v: zero}
gait:
  feet:
    - {name: LF, frames: [FL_FOOT]}
    - {name: RF, frames: [FR_FOOT]}
    - {name: LH, frames: [HL_FOOT]}
    - {name: RH, frames: [HR_FOOT]}
  name: jump
  steps: 1
  step_knots: 15
  support_knots: 30
  step_length: 0.1
  step_height: 0.03
  mu: 0.7
  cone_weight: 100
  com_weight: 10000
  impulse_weight: 10
  gains: [0, 50]
costs:
  - {type: state, reference: standing, weights: [0, 0, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-3}
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static}
output: {frames: [FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT]}
