# Lesson 11, step 1: the quadruped walks, trots, paces or bounds four steps (gait.name, a choice of
# the lesson). Feet [LF, RF, LH, RH] = FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT, 3d point contacts
# (kd = 50 /s, Euler). Each step swings one foot (walk) or a pair (trot: diagonal, pace: lateral,
# bound: front then hind) for 10 knots on an arc, then 6 knots of four-foot support; an impulse at
# every touch-down. Friction cones (4-facet pyramids, weight 100) on every stance foot and impulse;
# the centre of mass follows the mean of the planned footholds (com_weight); each landing impulse
# weighs ½ w ‖Λ‖² (impulse_weight), so a foot lands rather than strikes.
robot: {urdf: ../../assets/robots/quadruped.urdf, srdf: ../../assets/robots/quadruped.srdf, root: free}
horizon: {dt: 0.01, integrator: euler}
initial_state: {q: standing, v: zero}
gait:
  feet:
    - {name: LF, frames: [FL_FOOT]}
    - {name: RF, frames: [FR_FOOT]}
    - {name: LH, frames: [HL_FOOT]}
    - {name: RH, frames: [HR_FOOT]}
  name: trot
  steps: 4
  step_knots: 10
  support_knots: 6
  step_length: 0.08
  step_height: 0.04
  mu: 0.7
  cone_weight: 100
  com_weight: 10000
  impulse_weight: 10
  gains: [0, 50]
costs:
  - {type: state, reference: standing, weights: [0, 0, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-3}
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static, stop: 1.0e-6}
output: {frames: [FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT]}
