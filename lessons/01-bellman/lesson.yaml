id: 01-bellman
title: Optimal control and Bellman's principle
summary: >-
  A point mass on a line: running costs plus a terminal cost under linear dynamics. The problem
  is linear-quadratic, so DDP solves it in one iteration and its gains are a Riccati recursion.
steps:
  - title: The LQ problem and its value function
    problem:
      robot: {urdf: ../../assets/robots/point_mass.urdf, root: fixed}
      horizon: {knots: 50, dt: 0.02, integrator: euler}
      initial_state: {q: [0.0], v: [0.0]}
      phases:
        - {knots: 50, dynamics: free}
      costs:
        - {type: state, reference: [1.0, 0.0], weight: 1.0, stage: running}
        - {type: control, weight: 0.1, stage: running}
        - {type: state, reference: [1.0, 0.0], weight: 100.0, stage: terminal}
      solver: {name: ddp, max_iterations: 10, initial_guess: rollout, regularization: 0}
      output: {frames: [mass]}
    parameters:
      - name: target
        keys: ["costs[0].reference[0]", "costs[2].reference[0]"]
        default: 1.0
        min: -3.0
        max: 3.0
        unit: m
        meaning: where the mass should be (running and terminal state reference)
      - name: control_weight
        keys: ["costs[1].weight"]
        default: 0.1
        min: 0.001
        max: 100.0
        unit: ""
        meaning: price of force in the running cost
      - name: terminal_weight
        keys: ["costs[2].weight"]
        default: 100.0
        min: 0.0
        max: 10000.0
        unit: ""
        meaning: weight of the terminal cost (the value function at the last knot)
    checks:
      - {kind: converged, within: 1}
      - {kind: iterations_at_most, value: 1}
      - {kind: matches_riccati, tolerance: 1.0e-8}
      - {kind: final_frame_near, frame: mass, target: [{param: target}, 0.0, 0.0], tolerance: 0.1}
    figures:
      iterations: {measure: iterations, value: 1, text: "one"}
      vxx_end: {measure: vxx_max_eig, knot: 49, value: 100, tolerance: 5}
      vxx_start: {measure: vxx_max_eig, knot: 0, value: 3, tolerance: 0.5}
      K_argmax: {measure: K_norm_argmax, value: 40}
      K_max: {measure: K_norm_max, value: 54}
      quu: {measure: quu_min_eig, knot: 0, value: 2.2e-3, text: "2.2\\cdot10^{-3}"}
      expected: {measure: expected_reduction, iteration: 0, alpha: 1.0, value: 49.15}
      actual: {measure: actual_reduction, iteration: 0, alpha: 1.0, value: 49.15}
      riccati: {measure: matches_riccati, value: 1.0e-14, text: "10^{-14}", compare: at_most, tolerance: 0}
      end: {measure: final_frame, frame: mass, axis: x, value: 0.978}
      end_2: {measure: final_frame, frame: mass, axis: x, value: 1.956, params: {target: 2.0}}
      end_m3: {measure: final_frame, frame: mass, axis: x, value: -2.934, params: {target: -3.0}}
      end_cw100: {measure: final_frame, frame: mass, axis: x, value: 0.18, params: {control_weight: 100.0}}
      it_cw100: {measure: iterations, value: 1, text: "one", params: {control_weight: 100.0}}
      end_cw3: {measure: final_frame, frame: mass, axis: x, value: 0.991, params: {control_weight: 0.001}}
      end_tw0: {measure: final_frame, frame: mass, axis: x, value: 0.23, params: {terminal_weight: 0.0}}
      it_tw0: {measure: iterations, value: 1, text: "one", params: {terminal_weight: 0.0}}
