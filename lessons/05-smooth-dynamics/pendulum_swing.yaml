# The single pendulum swinging freely from 1 rad at rest, no torque (the only cost is the price of
# torque, so the rollout of u = 0 is optimal and the solver stops at iteration 0). The lesson's
# sliders set the integrator, dt and the number of knots (the horizon is knots · dt).
robot: {urdf: ../../assets/robots/pendulum.urdf, root: fixed}
horizon: {knots: 100, dt: 0.01, integrator: euler}
initial_state: {q: [1.0], v: [0.0]}
phases:
  - {knots: 100, dynamics: free}
costs:
  - {type: control, weight: 1.0, stage: running}
solver: {name: fddp, max_iterations: 10, initial_guess: rollout, stop: 1.0e-9}
output: {frames: [tip]}
