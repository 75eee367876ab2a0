# Crocoddyl's quadrupedal walk (solo12) as a problem file, written here from the example's
# description (../shared/ANCHORS.md, "Walking"): the feet FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT (3d point
# contacts, Baumgarte gains [0, 50]), dt 1e-2, Euler. The example's first walk: 2 knots on four
# feet, the steps RH and RF of 25 knots each swinging half a step (0.075 m) forward, 2 knots on four
# feet, the steps LH and LF swinging 0.15 m, all on 0.1 m arcs, an impulse at every touch-down; the
# last touch-down knot ends it (the example ends on the impulse): T = 105 running knots + 4
# impulses = 109 (the example's 108).
# Costs as the example's: CoM tracking (1e6, the CoM following the feet, on x, y and z: com_weights), swing-foot tracking
# (1e6), foot placement at touch-down (1e8), friction cones μ 0.7 (4 facets, 1e1), state
# regularisation 1e1 (weights² of base position 0, orientation 500, joints 0.01, base velocity 10,
# joint velocities 1), control 1e-1.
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
# And with the example's friction-cone weight (1e1) solo12's 2.5 kg pulls on the floor at its last
# knots: the cones weigh 1e2 here.
robot:
  urdf: ../../../../shared/robots/solo_description/robots/solo12.urdf
  srdf: ../../../../shared/robots/solo_description/srdf/solo.srdf
  root: free
horizon: {dt: 0.01, integrator: euler}
initial_state: {q: standing, v: zero}
gait:
  feet:
    - {name: LF, frames: [FL_FOOT]}
    - {name: RF, frames: [FR_FOOT]}
    - {name: LH, frames: [HL_FOOT]}
    - {name: RH, frames: [HR_FOOT]}
  sequence:
    - {knots: 2}
    - {swing: [RH], knots: 25, length: 0.075, height: 0.1}
    - {swing: [RF], knots: 25, length: 0.075, height: 0.1}
    - {knots: 2}
    - {swing: [LH], knots: 25, length: 0.15, height: 0.1}
    - {swing: [LF], knots: 25, length: 0.15, height: 0.1}
    - {knots: 1}
  mu: 0.7
  cone_weight: 100
  swing_weight: 1.0e6
  touchdown_weight: 1.0e8
  com_weight: 1.0e6
  com_weights: [1, 1, 1]
  gains: [0, 50]
  arc: smooth
  impulse_weight: 1.0e3
costs:
  - {type: state, reference: standing, weights: [0, 0, 0, 250000, 250000, 250000, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 100, 100, 100, 100, 100, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 10.0}
  - {type: control, weight: 0.1}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static, regularization: 0.1}
