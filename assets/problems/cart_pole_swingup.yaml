# Cart-pole swing-up: the pole (hinge = 0 is upright, pole_tip at z = 0.7 m above the rail) starts
# hanging down at rest, hinge = π + 0.05 rad (exactly π is a saddle: every gradient vanishes), and
# must end upright and at rest with the cart back at x = 0. The hinge is passive; only the cart is
# pushed (nu = 1, the slider force, |u| ≤ 100 N: robot.actuation.effort, the URDF's value).
#
# Costs:
# - control (running, 0.01): the price of the cart force; with nothing else it decides how hard
#   the cart pumps.
# - pole_tip translation (running 1, terminal 1000; x and z only, the tip's y is the hinge offset):
#   the task. Written on the tip's position rather than on the angle, so it does not care whether
#   upright is reached at 0 or ±2π.
# - state (running 0.1, weights x 1, ẋ 0.1, θ̇ 0.01; no weight on θ): keeps the cart near the middle
#   and the motion calm.
# - joint_limits (running barrier): the rail's ±2.5 m (and the hinge's ±2π). With it the Box2D
#   mirror also enforces the URDF limits, which is why the start is π + 0.05 and not π − 0.05: from
#   π − 0.05 the plan ends at θ = 2π, right on the hinge's limit (with euler the closed-loop replay
#   then jammed against it and drove the cart to the end of the rail); from π + 0.05 it ends at 0.
# - torque_limits (running barrier) with box-fddp: the cart force within ±100 N (not active here:
#   the plan needs at most 13.6 N).
# - state (terminal 100, weights x 1, ẋ 1, θ̇ 1): at rest, cart at x = 0.
#
# rk4 rather than euler: the plan is then close enough to continuous time that the closed-loop
# Box2D replay ends 0.0015 rad from it (euler: 0.011 rad).
#
# Result (`build/bin/sandbox solve assets/problems/cart_pole_swingup.yaml --box2d`): converged in
# 171 box-fddp iterations (≈1 s), cost 1.1647. The pole first swings up to θ = 5.87 rad, falls back
# through the bottom and comes up on the other side, ending at θ = 2e-4 rad, ẋ, θ̇ ≈ 3e-4, cart
# x = -2e-4 m (|x| ≤ 0.43 m throughout), pole_tip at (-1e-4, 0.125, 0.7000). Box2D closed loop
# (u + K δx): final errors hinge 1.5e-3 rad, slider 7e-6 m (max along the way 0.020 rad /
# 0.020 m). Open loop (controls only) falls off the unstable top: final hinge error 2.7 rad.
robot: {urdf: ../robots/cart_pole.urdf, root: fixed, actuation: {unactuated: [hinge], effort: [100.0]}}
horizon: {knots: 150, dt: 0.02, integrator: rk4}                 # 3 s
initial_state: {q: [0.0, 3.19159265359], v: [0.0, 0.0]}         # [x, θ]: hanging, θ = π + 0.05
phases:
  - {knots: 150, dynamics: free}
costs:
  - {type: control, weight: 0.01, stage: running}
  - {type: frame_translation, frame: pole_tip, target: [0.0, 0.125, 0.7], weights: [1, 0, 1], weight: 1.0, stage: running}
  - {type: state, reference: [0, 0, 0, 0], weights: [1, 0, 0.1, 0.01], weight: 0.1, stage: running}
  - {type: joint_limits, weight: 1000.0, stage: running}
  - {type: torque_limits, weight: 1000.0, stage: running}
  - {type: frame_translation, frame: pole_tip, target: [0.0, 0.125, 0.7], weights: [1, 0, 1], weight: 1000.0, stage: terminal}
  - {type: state, reference: [0, 0, 0, 0], weights: [1, 0, 1, 1], weight: 100.0, stage: terminal}
solver: {name: box-fddp, max_iterations: 300, initial_guess: rollout, stop: 1.0e-6}
output: {frames: [pole_tip]}
