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
    figures:
      k47_first: {measure: knot, iteration: 0, knot: 47, field: kNorm, value: 1.4e5, text: "1.4\\cdot10^5"}
      promise_first: {measure: expected_reduction, iteration: 0, alpha: 1.0, value: 79.5}
      reg_peak: {measure: reg_peak, value: 1.0e-6, text: "10^{-6}"}
      alpha_accepted: {measure: alpha, iteration: 3, value: 0.001953125, text: "2^{-9}"}
      k47_accepted: {measure: knot, iteration: 3, knot: 47, field: kNorm, value: 257}
      alpha_4: {measure: alpha, iteration: 4, value: 0.0625, text: "\\tfrac1{16}"}
      alpha_5: {measure: alpha, iteration: 5, value: 0.25, text: "\\tfrac14"}
      alpha_17: {measure: alpha, iteration: 17, value: 0.5, text: "\\tfrac12"}
      alpha_18: {measure: alpha, iteration: 18, value: 1.0, text: "1"}
      reg_final: {measure: reg_final, value: 1.0e-9, text: "10^{-9}"}
      iterations: {measure: iterations, value: 21}
      tip_error: {measure: final_frame_distance, frame: tip, target: [0.0, 0.0, 2.0], value: 5e-5, text: "5\\cdot10^{-5}"}
      backward_failures: {measure: backward_failures, value: 1, text: "one"}
      failed_searches: {measure: failed_line_searches, value: 3, text: "three"}
      quu_first: {measure: knot, iteration: 0, knot: 10, field: QuuMinDiag, value: 1.2e-9, text: "1.2\\cdot10^{-9}"}
      quu_accepted: {measure: knot, iteration: 3, knot: 10, field: QuuMinDiag, value: 1.15e-6, text: "1.15\\cdot10^{-6}"}
      cw6_failures: {measure: backward_failures, value: 0, text: "no", params: {control_weight: 1.0e-6}}
      cw6_searches: {measure: failed_line_searches, value: 4, text: "four", params: {control_weight: 1.0e-6}}
      cw6_peak: {measure: reg_peak, value: 1.0e-6, text: "10^{-6}", params: {control_weight: 1.0e-6}}
      cw6_iterations: {measure: iterations, value: 76, params: {control_weight: 1.0e-6}}
      cw4_peak: {measure: reg_peak, value: 0, params: {control_weight: 1.0e-4}}
      cw4_iterations: {measure: iterations, value: 105, params: {control_weight: 1.0e-4}}
      cw2_iterations: {measure: iterations, value: 166, params: {control_weight: 0.01}}
      reg9_failures: {measure: backward_failures, value: 0, text: "no", params: {initial_regularization: 1.0e-9}}
      reg9_iterations: {measure: iterations, value: 21, params: {initial_regularization: 1.0e-9}}
      reg1_reg1: {measure: reg, iteration: 1, value: 0.1, params: {initial_regularization: 1.0}}
      reg1_reg2: {measure: reg, iteration: 2, value: 0.01, params: {initial_regularization: 1.0}}
      reg1_searches: {measure: failed_line_searches, value: 0, text: "a single", params: {initial_regularization: 1.0}}
      reg1_iterations: {measure: iterations, value: 22, params: {initial_regularization: 1.0}}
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
    figures:
      initial_gap: {measure: initial_gaps, value: 0.403}
      full_step_rise: {measure: actual_reduction, iteration: 0, alpha: 1.0, value: -78, tolerance: 1.0}
      alpha_0: {measure: alpha, iteration: 0, value: 0.5, text: "\\tfrac12"}
      gap_after_0: {measure: gaps_after, iteration: 0, value: 0}
      closed_after: {measure: gaps_closed_after, value: 0}
      iterations: {measure: iterations, value: 14}
      cost: {measure: cost, value: 1.35886}
      s1_searches: {measure: failed_line_searches, value: 5, text: "five", params: {start_angle: 1.0}}
      s1_gap: {measure: initial_gaps, value: 0.707, params: {start_angle: 1.0}}
      s1_reg: {measure: reg, iteration: 5, value: 1.0e-4, text: "10^{-4}", params: {start_angle: 1.0}}
      s1_closed: {measure: gaps_closed_after, value: 5, params: {start_angle: 1.0}}
      s1_converged: {measure: converged, value: 0, text: "does not converge", params: {start_angle: 1.0}}
      s15_iterations: {measure: iterations, value: 177, params: {start_angle: 1.5}}
      r1_searches: {measure: failed_line_searches, value: 200, params: {initial_regularization: 1.0}}
      r1_rise: {measure: actual_reduction, iteration: 0, alpha: 1.0, value: -1.33, text: "1.33", params: {initial_regularization: 1.0}}
      r1_rise_last: {measure: actual_reduction, iteration: 0, alpha: 0.0009765625, value: -2.07, text: "2.07", params: {initial_regularization: 1.0}}
      r1_reg: {measure: reg_peak, value: 1.0e9, text: "10^9", params: {initial_regularization: 1.0}}
      r1_gaps: {measure: gaps, value: 0.403, params: {initial_regularization: 1.0}}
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
    figures:
      alpha_0: {measure: alpha, iteration: 0, value: 0.5, text: "\\tfrac12"}
      alpha_1: {measure: alpha, iteration: 1, value: 0.5, text: "\\tfrac12"}
      alpha_2: {measure: alpha, iteration: 2, value: 0.5, text: "\\tfrac12"}
      alpha_3: {measure: alpha, iteration: 3, value: 0.125, text: "\\tfrac18"}
      alpha_4: {measure: alpha, iteration: 4, value: 0.25, text: "\\tfrac14"}
      alpha_5: {measure: alpha, iteration: 5, value: 0.5, text: "\\tfrac12"}
      initial_gap: {measure: initial_gaps, value: 0.403}
      gap_0: {measure: gaps_after, iteration: 0, value: 0.201}
      gap_1: {measure: gaps_after, iteration: 1, value: 0.101}
      gap_2: {measure: gaps_after, iteration: 2, value: 0.0504}
      gap_3: {measure: gaps_after, iteration: 3, value: 0.0441}
      gap_4: {measure: gaps_after, iteration: 4, value: 0.0330}
      gap_5: {measure: gaps_after, iteration: 5, value: 0.0165}
      closed_after: {measure: gaps_closed_after, value: 6}
      ratio_error: {measure: gaps_shrink_by_step, value: 1.0e-13, text: "10^{-13}", compare: at_most, tolerance: 0}
      iterations: {measure: iterations, value: 14}
      cost: {measure: cost, value: 1.35886}
      s1_iterations: {measure: iterations, value: 13, params: {start_angle: 1.0}}
      s15_closed: {measure: gaps_closed_after, value: 2, params: {start_angle: 1.5}}
      s15_gap: {measure: initial_gaps, value: 0.838, params: {start_angle: 1.5}}
      s15_gap_0: {measure: gaps_after, iteration: 0, value: 0.419, params: {start_angle: 1.5}}
      s15_gap_1: {measure: gaps_after, iteration: 1, value: 0.314, params: {start_angle: 1.5}}
      s15_iterations: {measure: iterations, value: 20, params: {start_angle: 1.5}}
      r1_alpha: {measure: alpha, iteration: 0, value: 1, text: "a full one", params: {initial_regularization: 1.0}}
      r1_closed: {measure: gaps_closed_after, value: 0, text: "at once", params: {initial_regularization: 1.0}}
      r1_iterations: {measure: iterations, value: 58, params: {initial_regularization: 1.0}}
