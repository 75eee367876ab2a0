# Lesson 12: the humanoid walks four steps of 20 cm on 6d soles. Feet: left_sole, right_sole (6d
# contacts, kd = 30 /s, Euler at 20 ms); each step swings one foot for 20 knots on a 5 cm arc, with
# 4 knots of double support between, an impulse at every touch-down. Each stance sole keeps its
# whole wrench inside the contact wrench cone (wrench_cone: friction μ 0.7, centre of pressure inside
# ±0.10 × ±0.05 m of its ±0.11 × ±0.06 m sole, yaw torque; weight 10), the landing ones too; the
# CoM follows the feet. Every motor is sized to 40 N·m here (robot.actuation.effort, in the order
# of the controls: left leg, right leg, torso, left arm, right arm), which Box-FDDP holds; a barrier
# keeps the joints inside the URDF's limits. costs[3] weighs the angular momentum about the
# vertical, L_z (weight 0 here: lesson 12, step 2, raises it).
# The solver starts at regularisation 0.1, as Crocoddyl's gait examples do: from 1e-9 the first
# rollouts of this guess diverge, and eight iterations went to raising it.
robot:
  urdf: ../../assets/robots/humanoid.urdf
  srdf: ../../assets/robots/humanoid.srdf
  root: free
  actuation: {effort: [40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40]}
horizon: {dt: 0.02, integrator: euler}
initial_state: {q: half_sitting, v: zero}
gait:
  feet:
    - {name: left, frames: [left_sole], type: 6d, half_lengths: [0.1, 0.05]}
    - {name: right, frames: [right_sole], type: 6d, half_lengths: [0.1, 0.05]}
  name: walk
  steps: 4
  step_knots: 20
  support_knots: 4
  step_length: 0.2
  step_height: 0.05
  mu: 0.7
  cone_weight: 10
  com_weight: 10000
  impulse_weight: 1
  gains: [0, 30]
costs:
  - {type: state, reference: half_sitting, weights: [0, 0, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-3}
  - {type: joint_limits, weight: 1000.0}
  - {type: centroidal_momentum, weights: [0, 0, 0, 0, 0, 1], weight: 0.0}
solver: {name: box-fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-6, regularization: 0.1}
output: {frames: [left_sole, right_sole]}
