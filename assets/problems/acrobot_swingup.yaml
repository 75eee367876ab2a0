# Acrobot swing-up: two links hanging at rest from a passive shoulder (q = [0.05, 0]: exactly 0 is
# a saddle of the cost), only the elbow driven, |τ| ≤ 15 N·m (robot.actuation.effort, in place of
# the URDF's 20 N·m), to both links straight up (q = [π, 0], the tip 2.0 m above the pivot) in
# 5 s. nv = 2 but nu = 1: the actuation matrix is S = [0; 1], τ = S u = (0, u).
#
# Costs:
# - control (running, 0.01): the price of elbow torque.
# - tip translation (running 1, terminal 1000; x and z): the task.
# - state (running 1, weights only on the joint velocities, 0.01): damps the motion.
# - joint_limits (running barrier): the URDF's ±2π; the Box2D mirror then enforces them too.
# - state (terminal 100, reference [π, 0, 0, 0]): at rest, at this upright configuration.
# box-fddp keeps the elbow torque inside ±15 N·m (the bound is reached: the swing needs more).
#
# rk4 at dt = 0.01: the closed-loop Box2D replay then stays within 0.05 rad of the plan (euler at
# the same dt: 0.59 rad; rk4 at dt = 0.02: the replay falls off the top).
#
# Result (`build/bin/sandbox solve assets/problems/acrobot_swingup.yaml --box2d`): converged in
# 196 box-fddp iterations (≈1 s), cost 11.814; the tip ends at (−0.0036, 0, 1.99996) m, max |τ| =
# 15 N·m (the bound). With fddp (no bounds) the solver stops in a worse local minimum (cost 1331,
# tip at 1.41 m) with peaks of 42 N·m; with a 10 N·m bound box-fddp stops at 1.62 m. Box2D closed
# loop: joints within 0.046 rad of ours, tip 0.6 mm at the end; open loop falls off (7.8 rad).
robot: {urdf: ../robots/acrobot.urdf, root: fixed, actuation: {unactuated: [joint1], effort: [15.0]}}
horizon: {knots: 500, dt: 0.01, integrator: rk4}                 # 5 s
initial_state: {q: [0.05, 0.0], v: [0.0, 0.0]}
phases:
  - {knots: 500, dynamics: free}
costs:
  - {type: control, weight: 0.01, stage: running}
  - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weights: [1, 0, 1], weight: 1.0, stage: running}
  - {type: state, weights: [0, 0, 0.01, 0.01], weight: 1.0, stage: running}
  - {type: joint_limits, weight: 1000.0, stage: running}
  - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weights: [1, 0, 1], weight: 1000.0, stage: terminal}
  - {type: state, reference: [3.14159265359, 0.0, 0.0, 0.0], weights: [1, 1, 1, 1], weight: 100.0, stage: terminal}
solver: {name: box-fddp, max_iterations: 500, initial_guess: rollout, stop: 1.0e-6}
output: {frames: [tip]}
