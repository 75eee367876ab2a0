# Crocoddyl's biped walk on Talos (talos_reduced: nq 39, nv 38, nu 32) as a problem file, written here
# from the example's description (../shared/ANCHORS.md, "Walking"): two 6d soles
# (left_sole_link, right_sole_link, Baumgarte gains [0, 50]), dt 0.0375, Euler. The example's first
# walk: 1 knot on both feet, a right step of 25 knots swinging half a step (0.3 m), 1 knot on both
# feet, a left step of 25 knots swinging 0.6 m, on 0.1 m arcs, an impulse at each touch-down; the
# last touch-down knot ends it: T = 53 running knots + 2 impulses = 55 (the example's 53).
# Costs as the example's: CoM tracking (1e6, on x, y and z: com_weights), swing-foot tracking (1e8), foot placement at
# touch-down (1e8), each stance sole's contact wrench cone (μ 0.7, sole ±0.1 × ±0.05 m, 1e1; 1e2 here, see below), state
# regularisation 1e1 (weights² of base position 0, orientation 500, joints 0.01, velocities 10),
# control 1e-1.
# FDDP from the example's initial guess and regularisation (xs = x0, us = quasiStatic,
# solve(xs, us, 100, False, 0.1): `regularization: 0.1`), at most 100 iterations.
# The example's state weights w enter its weighted quadratic activation squared
# (ActivationModelWeightedQuad(w**2)); `weights` here are the activation's own, so they are the
# squares of the weights above (orientation 500² = 250000, joints 0.01² = 1e-4, …).
# Two changes to the example's costs, so that the solution obeys the physics every gait is judged
# by (tests/unit/problem/physical_validity_test.cpp): smooth swing arcs (the foot leaves and lands
# with zero velocity, where the example's arc, tracked at 1e6, asks the foot to strike at ~1 m/s)
# and a soft landing (impulse_weight: ½ w ‖Λ‖² of each landing foot). Without them the solved walk
# breaks the centroidal momentum balance at touch-down (the plan pushes off its own impacts).
# And the wrench cones weigh 1e2: with the example's 1e1 the sole about to be loaded at knot 0
# (6 N of Talos' 900) has its centre of pressure outside the sole.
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
    - {swing: [right], knots: 25, length: 0.3, height: 0.1}
    - {knots: 1}
    - {swing: [left], knots: 25, length: 0.6, height: 0.1}
    - {knots: 1}
  mu: 0.7
  cone_weight: 100
  swing_weight: 1.0e8
  touchdown_weight: 1.0e8
  com_weight: 1.0e6
  com_weights: [1, 1, 1]
  gains: [0, 50]
  arc: smooth
  impulse_weight: 10
costs:
  - {type: state, reference: half_sitting, weights: [0, 0, 0, 250000, 250000, 250000, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100], weight: 10.0}
  - {type: control, weight: 0.1}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static, regularization: 0.1}
