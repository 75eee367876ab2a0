# Crocoddyl's quadrupedal walk (solo12) as a problem file, written here from the example's
# description (../shared/ANCHORS.md, "Walking"): the feet FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT (3d point
# contacts, Baumgarte gains [0, 50]), dt 1e-2, Euler; 2 knots on four feet, then the walk's four
# steps RH, RF, LH, LF of 25 knots each, swinging 0.15 m forward on 0.1 m arcs, an impulse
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
# impacts), and with the example's friction-cone weight (1e1) solo12's 2.5 kg pulls on the floor
# at knot 0 (2.3 N): the cones weigh 1e3 here.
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
    - {swing: [RH], knots: 25, length: 0.15, height: 0.1}
    - {swing: [RF], knots: 25, length: 0.15, height: 0.1}
    - {swing: [LH], knots: 25, length: 0.15, height: 0.1}
    - {swing: [LF], knots: 25, length: 0.15, height: 0.1}
    - {knots: 2}
  mu: 0.7
  cone_weight: 1000
  swing_weight: 1.0e6
  touchdown_weight: 1.0e8
  com_weight: 1.0e6
  gains: [0, 50]
  arc: smooth
  impulse_weight: 1.0e4
costs:
  - {type: state, reference: standing, weights: [0, 0, 0, 500, 500, 500, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10], weight: 10.0}
  - {type: control, weight: 0.1}
solver: {name: fddp, max_iterations: 100, initial_guess: quasi_static}
