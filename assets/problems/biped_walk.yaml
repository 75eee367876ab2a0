# The planar walker (assets/robots/planar_walker.urdf: a RABBIT-like biped with ankles and flat
# feet) takes four steps of 0.15 m (lesson 09). The gait block writes the phases: 10 knots of
# double support, a 25-knot swing of the left foot on an arc 4 cm high, double support, the right
# foot, … (`sandbox solve assets/problems/biped_walk.yaml --expand` prints the 109 phases it
# writes, one per knot while a foot swings, so that each knot has its own arc target). A foot is two contact points, heel and toe (planar contacts, kd = 50): four rows for the
# foot's three degrees of freedom, so the contact phases need the damping of lesson 06 (1e-6). Each
# touch-down is an impulse knot (both points land at once, the foot flat) whose next knot places the
# foot where its step ends (1e7); friction cones (mu 0.8) on every stance point and impulse.
# Each step moves a foot by 0.15 m; the feet take turns, so after four steps each foot is 0.3 m
# ahead, and the terminal state asks the torso to be there too.
# Costs: posture (root x free), controls 1e-4, feet flat (1e3), the terminal posture 0.3 m ahead.
# Motor limits of the URDF: hips and knees 150 N·m, ankles 60 N·m. The solver stops at a stop
# criterion of 1e-3 (the tail of the convergence is slow: by 300 iterations the cost has fallen by
# another 2 %).
#
# Result (`build/bin/sandbox solve assets/problems/biped_walk.yaml --box2d`): converged in 111
# fddp iterations (8 s); Box2D (closed loop) walks it: the torso advances 0.3002 m of the plan's
# 0.3003 m, no stance point slips by more than 0.3 mm, joints within 9.4e-3 rad. Open loop the
# replay falls (the joints leave ours by tens of rad).
robot: {urdf: ../robots/planar_walker.urdf, root: planar}
horizon: {knots: 150, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.814269, 1, 0, -0.3, 0.6, -0.3, -0.3, 0.6, -0.3], v: zero}
gait:
  feet:
    - {name: left, frames: [left_heel, left_toe]}
    - {name: right, frames: [right_heel, right_toe]}
  name: walk
  steps: 4
  step_knots: 25
  support_knots: 10
  step_length: 0.15
  step_height: 0.04
  mu: 0.8
  gains: [0, 50]
  damping: 1.0e-6
costs:
  - {type: state, reference: [0, 0.814269, 1, 0, -0.3, 0.6, -0.3, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0], weights: [0, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0}
  - {type: control, weight: 1.0e-4}
  - {type: frame_rotation, frame: left_foot, target: {rpy: [0, 0, 0]}, weight: 1000.0}
  - {type: frame_rotation, frame: right_foot, target: {rpy: [0, 0, 0]}, weight: 1000.0}
  - {type: state, reference: [0.3, 0.814269, 1, 0, -0.3, 0.6, -0.3, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0], weights: [10, 10, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 100.0, stage: terminal}
solver: {name: fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-3}
output: {frames: [left_heel, left_toe, right_heel, right_toe, torso]}
