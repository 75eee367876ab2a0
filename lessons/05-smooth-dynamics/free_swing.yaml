# The offset double pendulum swinging freely: no torque (the only cost is the price of torque,
# so the rollout of u = 0 is already optimal and the solver stops at iteration 0), released at
# rest from q = [1.0, 0.5] rad. 400 knots; the lesson's dt slider sets the horizon (400 dt).
robot: {urdf: ../../assets/robots/offset_pendulum.urdf, root: fixed}
horizon: {knots: 400, dt: 0.005, integrator: rk4}
initial_state: {q: [1.0, 0.5], v: [0.0, 0.0]}
phases:
  - {knots: 400, dynamics: free}
costs:
  - {type: control, weight: 1.0, stage: running}
solver: {name: fddp, max_iterations: 10, initial_guess: rollout, stop: 1.0e-9}
output: {frames: [tip]}
box2d: {dt: 0.001}                                              # Box2D's step (s)
