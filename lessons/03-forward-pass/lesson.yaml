id: 03-forward-pass
title: The forward pass
summary: >-
  The rollout with step length alpha, the expected versus the actual cost reduction, the
  regularisation that rises when Quu is singular or the step too long and falls again, and DDP
  versus FDDP from an infeasible guess (a two-link pendulum).
steps:
  - title: Line search and regularisation
    problem: two_link.yaml
    keep_matrices: [0, 3]   # the text compares their backward passes
    parameters:
      - name: control_weight
        keys: ["costs[0].weight"]
        default: 0.0
        min: 0.0
        max: 1.0
        unit: ""
        meaning: price of torque; at 0 Quu is singular at the early knots and ill-conditioned after
      - name: initial_regularization
        keys: ["solver.regularization"]
        default: 0.0
        min: 0.0
        max: 1000.0
        unit: ""
        meaning: regularisation added to the Quu and Vxx diagonals at the first iteration
    checks:
      - {kind: converged, within: 200}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 2.0], tolerance: 0.05}
      - {kind: regularization_rose, min_backward_failures: 1}
  - title: DDP from an infeasible guess
    problem:
      robot: {urdf: ../../assets/robots/two_link_pendulum.urdf, root: fixed}
      horizon: {knots: 50, dt: 0.05, integrator: euler}
      initial_state: {q: [0.5, 0.0], v: [0.0, 0.0]}
      phases:
        - {knots: 50, dynamics: free}
      costs:
        - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weight: 1.0, stage: running}
        - {type: state, weight: 0.001, stage: running}
        - {type: control, weight: 0.001, stage: running}
        - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weight: 10.0, stage: terminal}
        - {type: state, reference: [3.14159265359, 0.0, 0.0, 0.0], weights: [0.0, 0.0, 1.0, 1.0], weight: 10.0, stage: terminal}
      solver: {name: ddp, max_iterations: 200, initial_guess: zero, stop: 1.0e-6, regularization: 1.0e-9}
      output: {frames: [tip]}
    parameters:
      - name: start_angle
        keys: ["initial_state.q[0]"]
        default: 0.5
        min: -3.0
        max: 3.0
        unit: rad
        meaning: shoulder angle of x0, which the zero guess repeats at every knot
      - name: initial_regularization
        keys: ["solver.regularization"]
        default: 1.0e-9
        min: 0.0
        max: 1000.0
        unit: ""
        meaning: regularisation added to the Quu and Vxx diagonals at the first iteration
    checks:
      - {kind: converged, within: 200}
      - {kind: gaps_closed_at, iteration: 0}
      - {kind: gaps_below, value: 1.0e-9}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 2.0], tolerance: 0.05}
  - title: FDDP from the same infeasible guess
    problem:
      robot: {urdf: ../../assets/robots/two_link_pendulum.urdf, root: fixed}
      horizon: {knots: 50, dt: 0.05, integrator: euler}
      initial_state: {q: [0.5, 0.0], v: [0.0, 0.0]}
      phases:
        - {knots: 50, dynamics: free}
      costs:
        - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weight: 1.0, stage: running}
        - {type: state, weight: 0.001, stage: running}
        - {type: control, weight: 0.001, stage: running}
        - {type: frame_translation, frame: tip, target: [0.0, 0.0, 2.0], weight: 10.0, stage: terminal}
        - {type: state, reference: [3.14159265359, 0.0, 0.0, 0.0], weights: [0.0, 0.0, 1.0, 1.0], weight: 10.0, stage: terminal}
      solver: {name: fddp, max_iterations: 200, initial_guess: zero, stop: 1.0e-6, regularization: 1.0e-9}
      output: {frames: [tip]}
    parameters:
      - name: start_angle
        keys: ["initial_state.q[0]"]
        default: 0.5
        min: -3.0
        max: 3.0
        unit: rad
        meaning: shoulder angle of x0, which the zero guess repeats at every knot
      - name: initial_regularization
        keys: ["solver.regularization"]
        default: 1.0e-9
        min: 0.0
        max: 1000.0
        unit: ""
        meaning: regularisation added to the Quu and Vxx diagonals at the first iteration
    checks:
      - {kind: converged, within: 200}
      - {kind: gaps_closed_at, iteration: 6}
      - {kind: gaps_shrink_by_step, tolerance: 1.0e-9}
      - {kind: gaps_below, value: 1.0e-9}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 2.0], tolerance: 0.05}
