id: 02-backward-pass
title: The backward pass
summary: >-
  Pendulum swing-up: the Q-function derivatives, the gains j (the code's k) and K, and the
  value-function update, knot by knot from the end of the horizon to its start.
steps:
  - title: Swing-up, and the quantities of one backward pass
    problem: pendulum.yaml
    parameters:
      - name: tip_weight
        keys: ["costs[0].weight"]
        default: 1.0
        min: 0.0
        max: 100.0
        unit: ""
        meaning: running weight on the tip's distance to the point above the pivot
      - name: terminal_weight
        keys: ["costs[3].weight"]
        default: 1000.0
        min: 1.0
        max: 100000.0
        unit: ""
        meaning: terminal weight on the tip's distance to the point above the pivot
      - name: control_weight
        keys: ["costs[2].weight"]
        default: 0.01
        min: 0.0001
        max: 10.0
        unit: ""
        meaning: price of torque in the running cost
    checks:
      - {kind: converged, within: 200}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 1.0], tolerance: 0.05}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.1}
    figures:
      quu_mid: {measure: quu_min_eig, knot: 50, value: 2.4e-4, text: "2.4\\cdot10^{-4}"}
      quu_last: {measure: quu_min_eig, knot: 99, value: 3.8e-2, text: "3.8\\cdot10^{-2}"}
      vxx_early: {measure: vxx_max_eig, knot: 0, value: 0.21}
      vxx_95: {measure: vxx_max_eig, knot: 95, value: 14}
      vxx_99: {measure: vxx_max_eig, knot: 99, value: 962}
      K_0: {measure: K_norm, knot: 0, value: 5}
      K_argmax: {measure: K_norm_argmax, value: 98}
      K_max: {measure: K_norm_max, value: 650, tolerance: 5}
      k_late: {measure: knot, iteration: 140, knot: 99, field: kNorm, value: 1.0e-9, compare: at_most, tolerance: 0, text: "10^{-9}"}
      iterations: {measure: iterations, value: 141}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.1, compare: at_most, tolerance: 0}
      tw_vxx: {measure: vxx_max_eig, knot: 99, value: 7000, tolerance: 500, params: {terminal_weight: 10000.0}}
      tw_iterations: {measure: iterations, value: 141, params: {terminal_weight: 10000.0}}
      cw3_K: {measure: K_norm, knot: 0, value: 23, params: {control_weight: 0.001}}
      cw3_peak: {measure: max_abs_control, value: 58, params: {control_weight: 0.001}}
      peak: {measure: max_abs_control, value: 19}
      cw3_iterations: {measure: iterations, value: 18, params: {control_weight: 0.001}}
      cw4_peak: {measure: max_abs_control, value: 171, params: {control_weight: 0.0001}}
      cw4_converged: {measure: converged, value: 0, text: "does not converge", params: {control_weight: 0.0001}}
      tip0_iterations: {measure: iterations, value: 16, params: {tip_weight: 0.0}}
  - title: A shorter horizon
    problem: pendulum.yaml
    parameters:
      - name: dt
        keys: ["horizon.dt"]
        default: 0.015
        min: 0.005
        max: 0.03
        unit: s
        meaning: time step; with 100 knots the horizon is 100 dt
    checks:
      - {kind: converged, within: 100}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 1.0], tolerance: 0.05}
    figures:
      peak: {measure: max_abs_control, value: 20.5}
      peak_2s: {measure: max_abs_control, value: 19.2, params: {dt: 0.02}}
      iterations: {measure: iterations, value: 43}
      K_98: {measure: K_norm, knot: 98, value: 890, tolerance: 10}
      peak_05: {measure: max_abs_control, value: 29, params: {dt: 0.005}}
      iterations_05: {measure: iterations, value: 10, params: {dt: 0.005}}
      iterations_2s: {measure: iterations, value: 141, params: {dt: 0.02}}
      converged_03: {measure: converged, value: 0, text: "does not converge", params: {dt: 0.03}}
