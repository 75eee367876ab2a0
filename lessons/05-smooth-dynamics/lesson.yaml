id: 05-smooth-dynamics
title: Smooth dynamics
summary: >-
  M(q) v̇ + h(q, v) = τ on a double pendulum with offset masses: the articulated-body algorithm
  against the mass matrix and a solve, free motion side by side with Box2D, and what the
  integrators (semi-implicit Euler, RK4) do to the energy as the time step changes.
steps:
  - title: The equation of motion, two ways
    problem: ../../assets/problems/offset_pendulum_swingup.yaml
    parameters:
      - name: control_weight
        keys: ["costs[0].weight"]
        default: 0.01
        min: 0.001
        max: 1.0
        unit: ""
        meaning: price of torque in the running cost
    checks:
      - {kind: converged, within: 300}
      - {kind: aba_matches_crba, tolerance: 1.0e-9}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 1.3], tolerance: 0.01}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.02}
    figures:
      iterations: {measure: iterations, value: 181}
      aba: {measure: aba_matches_crba, value: 1.0e-13, text: "10^{-13}", compare: at_most, tolerance: 0}
      peak: {measure: max_abs_control, value: 18.5}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.011}
      cw_peak: {measure: max_abs_control, value: 8.9, params: {control_weight: 0.1}}
  - title: Free motion, beside Box2D
    problem: free_swing.yaml
    parameters:
      - name: start_angle
        keys: ["initial_state.q[0]"]
        default: 1.0
        min: 0.1
        max: 3.0
        unit: rad
        meaning: the upper link's angle at release (0 hangs down)
      - name: integrator
        keys: ["horizon.integrator"]
        choices: [rk4, euler]
        default: rk4
        unit: ""
        meaning: how our dynamics are integrated between knots (5 ms)
      - name: box2d_dt
        keys: ["box2d.dt"]
        default: 0.001
        min: 0.0001
        max: 0.005
        unit: s
        meaning: Box2D's time step
    checks:
      - {kind: iterations_at_most, value: 0}
      - {kind: box2d_agrees, replay: open_loop, joint: 0.1}
    figures:
      iterations: {measure: iterations, value: 0}
      box2d: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 0.052}
      euler_box2d: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 0.038, params: {integrator: euler}}
      fine_box2d: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 0.013, params: {box2d_dt: 0.00025}}
      high_box2d: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 2.2, params: {start_angle: 2.5}}
      energy: {measure: energy_error_below, value: 1.7e-6, text: "1.7\\cdot10^{-6}"}
      euler_energy: {measure: energy_error_below, value: 0.39, params: {integrator: euler}}
  - title: Integrators and energy
    problem: pendulum_swing.yaml
    view: {panel: compare, params: {integrator: rk4}}
    parameters:
      - name: integrator
        keys: ["horizon.integrator"]
        choices: [euler, rk4]
        default: euler
        unit: ""
        meaning: how the dynamics are integrated between knots
      - name: dt
        keys: ["horizon.dt"]
        default: 0.01
        min: 0.001
        max: 0.05
        unit: s
        meaning: the time step
      - name: knots
        keys: ["horizon.knots", "phases[0].knots"]
        default: 100
        min: 10
        max: 4000
        unit: ""
        meaning: the number of knots (the horizon is knots · dt)
    checks:
      - {kind: iterations_at_most, value: 0}
      - {kind: energy_error_below, value: 0.05}
    figures:
      e_max: {measure: energy_error_below, value: 0.0414}
      e_final: {measure: energy_error_below, over: final, value: 0.0293}
      e_max_40: {measure: energy_error_below, value: 0.0414, params: {knots: 4000}}
      e_final_40: {measure: energy_error_below, over: final, value: 0.0375, params: {knots: 4000}}
      e_max_5: {measure: energy_error_below, value: 0.0205, params: {dt: 0.005, knots: 200}}
      rk4_max: {measure: energy_error_below, value: 1.4e-8, text: "1.4\\cdot10^{-8}", params: {integrator: rk4}}
      rk4_max_40: {measure: energy_error_below, value: 3.0e-7, text: "3.0\\cdot10^{-7}", params: {integrator: rk4, knots: 4000}}
      rk4_max_5: {measure: energy_error_below, value: 7.3e-10, text: "7.3\\cdot10^{-10}", params: {integrator: rk4, dt: 0.005, knots: 200}}
