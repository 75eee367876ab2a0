# Double-pendulum swing-up: from hanging at rest (q = [0.1, 0]; q = 0 hangs straight down and is a
# saddle of the cost) to both links straight up, the tip above the pivot at z = 1.3 m
# (q = [π, 0]), at rest, in 2.5 s. Both joints are actuated, |τ| ≤ 30 N·m each (URDF effort).
#
# Costs:
# - control (running, 0.01): the price of torque.
# - tip translation (running 1, terminal 1000; x and z): the task. The tip can only be at
#   z = 1.3 m with both links straight up (0.8 + 0.5 m).
# - state (running 1, weights only on the joint velocities, 0.01): damps the motion.
# - joint_limits (running barrier): the URDF's ±2π; it also makes the Box2D mirror enforce them.
# - torque_limits (running barrier) with box-fddp: |τ| ≤ 30 N·m.
# - state (terminal 100, reference [π, 0, 0, 0], all weights 1): at rest, and at *this* upright
#   configuration. Without the angle terms (and joint_limits) the solver found uprights such as
#   q2 = −6.31 (euler; past the −2π limit) or, with rk4, one spinning the lower link to q2 = −56.
#
# Result (`build/bin/sandbox solve assets/problems/offset_pendulum_swingup.yaml --box2d`):
# converged in 181 box-fddp iterations (≈1 s), cost 1.7639; final state q = [3.1416, −0.0000],
# |v| ≤ 1e-4 rad/s, tip at (0.0000, 0, 1.3000). Along the way q1 ∈ [0.1, 3.26], q2 ∈ [−3.31, 0],
# max |τ| = 18.5 N·m (the limits stay inactive). Box2D closed loop (u + K δx): final errors
# joint1 < 1e-4 rad, joint2 1.0e-4 rad (max along the way 0.005 / 0.011 rad, tip ≤ 6 mm). Open
# loop (torques only) falls off the top: final errors 4.4 / 5.0 rad.
robot: {urdf: ../robots/offset_pendulum.urdf, root: fixed}
horizon: {knots: 125, dt: 0.02, integrator: rk4}                 # 2.5 s
initial_state: {q: [0.1, 0.0], v: [0.0, 0.0]}
phases:
  - {knots: 125, dynamics: free}
costs:
  - {type: control, weight: 0.01, stage: running}
  - {type: frame_translation, frame: tip, target: [0.0, 0.0, 1.3], weights: [1, 0, 1], weight: 1.0, stage: running}
  - {type: state, weights: [0, 0, 0.01, 0.01], weight: 1.0, stage: running}
  - {type: joint_limits, weight: 1000.0, stage: running}
  - {type: torque_limits, weight: 1000.0, stage: running}
  - {type: frame_translation, frame: tip, target: [0.0, 0.0, 1.3], weights: [1, 0, 1], weight: 1000.0, stage: terminal}
  - {type: state, reference: [3.14159265359, 0.0, 0.0, 0.0], weights: [1, 1, 1, 1], weight: 100.0, stage: terminal}
solver: {name: box-fddp, max_iterations: 300, initial_guess: rollout, stop: 1.0e-6}
output: {frames: [tip]}
