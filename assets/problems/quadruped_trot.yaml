# The quadruped trots four steps of 5 cm (a gait block example; issue 16's gaits grow from it).
# Feet [LF, RF, LH, RH] = FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT; a trot swings the diagonal pairs
# (LF + RH, then RF + LH) for 15 knots on 3 cm arcs, with 6 knots of four-foot support between;
# friction cones mu 0.7 on every stance foot and touch-down impulse, contact kd = 50 (Euler).
# Costs: posture (base x, y free), controls 1e-3, the centre of mass 0.1 m ahead at the end.
#
# Result (`build/bin/sandbox solve assets/problems/quadruped_trot.yaml`): converged in 86 fddp
# iterations (1.7 s); the base ends 0.107 m ahead. `--expand` prints the 64 phases the gait writes;
# solving that file gives the same result bit for bit (tests/sandbox).
robot: {urdf: ../robots/quadruped.urdf, srdf: ../robots/quadruped.srdf, root: free}
horizon: {knots: 90, dt: 0.01, integrator: euler}
initial_state: {q: standing, v: zero}
gait:
  feet:
    - {name: LF, frames: [FL_FOOT]}
    - {name: RF, frames: [FR_FOOT]}
    - {name: LH, frames: [HL_FOOT]}
    - {name: RH, frames: [HR_FOOT]}
  name: trot
  steps: 4
  step_knots: 15
  support_knots: 6
  step_length: 0.05
  step_height: 0.03
  mu: 0.7
  gains: [0, 50]
costs:
  - {type: state, reference: standing, weights: [0, 0, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 0.001}
  - {type: com_position, target: [0.1, 0, 0.2], weights: [1, 0, 0], weight: 100.0, stage: terminal}
solver: {name: fddp, max_iterations: 200, initial_guess: quasi_static}
