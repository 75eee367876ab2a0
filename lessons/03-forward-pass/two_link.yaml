# Two-link pendulum swing-up in 2.5 s: from hanging (q1 = 0.1 rad) to both links above the pivot
# (tip at z = 2 m, at rest). The running cost is the price of torque alone; the task is paid only
# at the end. With a zero control weight nothing is paid before the last knot.
robot: {urdf: ../../assets/robots/two_link_pendulum.urdf, root: fixed}
horizon: {knots: 50, dt: 0.05, integrator: euler}
initial_state: {q: [0.1, 0.0], v: [0.0, 0.0]}
phases:
  - {knots: 50, dynamics: free}
costs:
  - {type: control, weight: 0.0, stage: running}
  - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weight: 10.0, stage: terminal}
  - {type: state, reference: [3.14159265359, 0.0, 0.0, 0.0], weights: [0.0, 0.0, 1.0, 1.0], weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 200, initial_guess: rollout, stop: 1.0e-6, regularization: 0}
output: {frames: [tip]}
