# Crocoddyl's biped walk on Talos (talos_reduced: nq 39, nv 38, nu 32) as a problem file, written here
# from the example's description (../shared/ANCHORS.md, "Walking"): two 6d soles
# (left_sole_link, right_sole_link, Baumgarte gains [0, 50]), dt 0.0375, Euler; 1 knot on both
# feet, a right step and a left step of 25 knots each, 0.6 m forward on 0.1 m arcs, an impulse at
# each touch-down, 1 knot on both feet: T = 52 running knots + 2 impulses = 54 (Crocoddyl's
# example: 53). Costs as the example's: CoM tracking (1e6), swing-foot tracking (1e8), foot
# placement at touch-down (1e8), each stance sole's contact wrench cone (μ 0.7, sole ±0.1 × ±0.05
# m, 1e1), state regularisation 1e1 (base position 0, orientation 500, joints 0.01, velocities
# 10), control 1e-1. FDDP from the quasi-static guess, at most 100 iterations.
# Two changes to the example's costs, so that the solution obeys the physics every gait is judged
# by (tests/unit/problem/physical_validity_test.cpp): smooth swing arcs (the foot leaves and lands
# with zero velocity, where the example's arc, tracked at 1e6, asks the foot to strike at ~1 m/s)
# and a soft landing (impulse_weight: ½ w ‖Λ‖² of each landing foot). Without them the solved walk
# breaks the centroidal momentum balance at touch-down by 0.36–0.72 m g (the plan pushes off its own
# impacts).
robot:
  urdf: ../../../../shared/robots/talos_data/robots/talos_reduced.urdf
  srdf: ../../../../shared/robots/talos_data/srdf/talos.srdf
  root: free
horizon: {dt: 0.0375, integrator: euler}
initial_state: {q: half_sitting, v: zero}
gait:
  feet:
    - {name: left, frames: [left_sole_link], type: 6d, half_lengths: [0.1, 0.05]}
    - {name: right, frames: [right_sole_link], type: 6d, half_lengths: [0.1, 0.05]}
  sequence:
    - {knots: 1}
    - {swing: [right], knots: 25, length: 0.6, height: 0.1}
    - {swing: [left], knots: 25, length: 0.6, height: 0.1}
    - {knots: 1}
  mu: 0.7
  cone_weight: 10
  swing_weight: 1.0e8
  touchdown_weight: 1.0e8
  com_weight: 1.0e6
  gains: [0, 50]
  arc: smooth
  impulse_weight: 10
costs:
  - {type: state, reference: half_sitting, weights: [0, 0, 0, 500, 500, 500, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10], weight: 10.0}
  - {type: control, weight: 0.1}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static}
