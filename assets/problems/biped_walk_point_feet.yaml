# The same walk (biped_walk.yaml's gait, costs and horizon) on assets/robots/planar_biped.urdf,
# the walker without ankles: point feet (lesson 09). A point contact holds no moment, so the
# centre of pressure is the foot itself and the robot balances on it at every instant.
#
# Result (`build/bin/sandbox solve assets/problems/biped_walk_point_feet.yaml --box2d`): converged
# in 52 fddp iterations; the plan's torso advances 0.252 m of the 0.3 m the terminal cost asks;
# Box2D (closed loop) advances 0.249 m and slips a stance foot by 2.1 mm.
robot: {urdf: ../robots/planar_biped.urdf, root: planar}
horizon: {knots: 150, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.764269, 1, 0, -0.3, 0.6, -0.3, 0.6], v: zero}
gait:
  feet:
    - {name: left, frames: [left_foot]}
    - {name: right, frames: [right_foot]}
  name: walk
  steps: 4
  step_knots: 25
  support_knots: 10
  step_length: 0.15
  step_height: 0.04
  mu: 0.8
  gains: [0, 50]
costs:
  - {type: state, reference: [0, 0.764269, 1, 0, -0.3, 0.6, -0.3, 0.6, 0, 0, 0, 0, 0, 0, 0], weights: [0, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-4}
  - {type: state, reference: [0.3, 0.764269, 1, 0, -0.3, 0.6, -0.3, 0.6, 0, 0, 0, 0, 0, 0, 0], weights: [10, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 100.0, stage: terminal}
solver: {name: fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-3}
output: {frames: [left_foot, right_foot, torso]}
