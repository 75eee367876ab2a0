# The four-bar linkage (assets/robots/four_bar.urdf) turns its crank half a turn, from up
# (θ1 = -π/2) to down (θ1 = π/2), in 1 s, and stops (lesson 06). The URDF is an open tree; the
# loop closure joins coupler_end to rocker_end (planar: x and z, the notes' J_e λ_e), so the three
# joints keep one degree of freedom. Only the crank has a motor (coupler and rocker unactuated).
# The loop holds at the acceleration level (J v̇ + J̇ v = 0); Baumgarte gains [kp, kd] = [100, 20]
# pull the position back when the integrator lets it drift. Costs: controls (0.01), joint
# velocities (0.01), terminal crank angle π/2 and velocities 0 (1000). Box2D mirrors the loop as
# one more revolute joint.
#
# Result (`build/bin/sandbox solve assets/problems/four_bar_crank.yaml --box2d`): converged in 21
# fddp iterations; the loop's frames within 1e-7 m; Box2D closed loop within 1.5e-3 rad (open loop
# 2.5e-2 rad). Without gains the loop opens by 6.6 µm with rk4 and 6.6 mm with euler.
robot:
  urdf: ../robots/four_bar.urdf
  root: fixed
  actuation: {unactuated: [coupler_joint, rocker_joint]}
  loops: [{frames: [coupler_end, rocker_end], type: planar, gains: [100, 20]}]
horizon: {knots: 100, dt: 0.01, integrator: rk4}
initial_state: {q: [-1.570796326795, 1.188404169350, -1.500371889495], v: zero}
costs:
  - {type: control, weight: 0.01, stage: running}
  - {type: state, reference: [0, 0, 0, 0, 0, 0], weights: [0, 0, 0, 1, 1, 1], weight: 0.01, stage: running}
  - {type: state, reference: [1.570796326795, 0, 0, 0, 0, 0], weights: [1, 0, 0, 1, 1, 1], weight: 1000.0, stage: terminal}
solver: {name: fddp, max_iterations: 200, initial_guess: rollout, stop: 1.0e-9}
output: {frames: [coupler_end, rocker_end]}
