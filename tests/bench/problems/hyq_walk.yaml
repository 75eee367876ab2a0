# Crocoddyl's quadrupedal walk (HyQ) as a problem file, written here from the example's
# description (../shared/ANCHORS.md, "Walking"): the feet lf_foot, rf_foot, lh_foot, rh_foot (3d point
# contacts, Baumgarte gains [0, 50]), dt 1e-2, Euler; 2 knots on four feet, then the walk's four
# steps RH, RF, LH, LF of 25 knots each, swinging 0.25 m forward on 0.25 m arcs, an impulse
# at every touch-down, and 2 knots on four feet at the end: T = 104 running knots + 4 impulses = 108.
# Costs as the example's: CoM tracking (1e6, the CoM following the feet), swing-foot tracking
# (1e6), foot placement at touch-down (1e8), friction cones μ 0.7 (4 facets, 1e1), state
# regularisation 1e1 (base position 0, orientation 500, joints 0.01, velocities 10), control 1e-1.
# FDDP from the quasi-static guess (the example's xs = x0, us = quasiStatic), at most 100 iterations.
# Two changes to the example's costs, so that the solution obeys the physics every gait is judged
# by (tests/unit/problem/physical_validity_test.cpp): smooth swing arcs (the foot leaves and lands
# with zero velocity, where the example's arc, tracked at 1e6, asks the foot to strike at ~1 m/s)
# and a soft landing (impulse_weight: ½ w ‖Λ‖² of each landing foot). Without them the solved walk
# breaks the centroidal momentum balance at touch-down by 0.36–0.72 m g (the plan pushes off its own
# impacts).
robot:
  urdf: ../../../../shared/robots/hyq_description/robots/hyq_no_sensors.urdf
  srdf: ../../../../shared/robots/hyq_description/srdf/hyq.srdf
  root: free
horizon: {dt: 0.01, integrator: euler}
initial_state: {q: standing, v: zero}
gait:
  feet:
    - {name: LF, frames: [lf_foot]}
    - {name: RF, frames: [rf_foot]}
    - {name: LH, frames: [lh_foot]}
    - {name: RH, frames: [rh_foot]}
  sequence:
    - {knots: 2}
    - {swing: [RH], knots: 25, length: 0.25, height: 0.25}
    - {swing: [RF], knots: 25, length: 0.25, height: 0.25}
    - {swing: [LH], knots: 25, length: 0.25, height: 0.25}
    - {swing: [LF], knots: 25, length: 0.25, height: 0.25}
    - {knots: 2}
  mu: 0.7
  cone_weight: 10
  swing_weight: 1.0e6
  touchdown_weight: 1.0e8
  com_weight: 1.0e6
  gains: [0, 50]
  arc: smooth
  impulse_weight: 10
costs:
  - {type: state, reference: standing, weights: [0, 0, 0, 500, 500, 500, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10], weight: 10.0}
  - {type: control, weight: 0.1}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static}
