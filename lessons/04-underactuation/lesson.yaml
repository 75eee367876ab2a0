id: 04-underactuation
title: Underactuation
summary: >-
  Robots with fewer motors than degrees of freedom: the actuation matrix S in τ = S u, a cart-pole
  and an acrobot that swing up through coupling alone, torque limits that Box-FDDP respects and
  an unconstrained solve ignores, and a hopper whose floating base has no motor at all.
steps:
  - title: The cart-pole, one force for two degrees of freedom
    problem: ../../assets/problems/cart_pole_swingup.yaml
    parameters:
      - name: effort
        keys: ["robot.actuation.effort[0]"]
        default: 6.0
        min: 2.0
        max: 100.0
        unit: N
        meaning: the cart motor's force limit, |u| ≤ effort (box-fddp's bounds)
    checks:
      - {kind: converged, within: 300}
      - {kind: final_frame_near, frame: pole_tip, target: [0.0, 0.125, 0.7], tolerance: 0.01}
      - {kind: max_abs_control, value: {param: effort}, at_least: {param: effort}}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.05}
    figures:
      nv: {measure: nv, value: 2}
      nu: {measure: nu, value: 1}
      iterations: {measure: iterations, value: 165}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.015}
      free_peak: {measure: max_abs_control, value: 13.6, params: {effort: 100.0}}
      free_iterations: {measure: iterations, value: 171, params: {effort: 100.0}}
      e4_iterations: {measure: iterations, value: 69, params: {effort: 4.0}}
      e4_cost: {measure: cost, value: 1.48, params: {effort: 4.0}}
      cost: {measure: cost, value: 1.15}
  - title: The acrobot, a motor at the elbow only
    problem: ../../assets/problems/acrobot_swingup.yaml
    parameters:
      - name: effort
        keys: ["robot.actuation.effort[0]"]
        default: 15.0
        min: 5.0
        max: 50.0
        unit: N·m
        meaning: the elbow motor's torque limit, |u| ≤ effort
      - name: solver
        keys: ["solver.name"]
        choices: [box-fddp, fddp]
        default: box-fddp
        unit: ""
        meaning: box-fddp keeps u inside the limits; fddp ignores them
    checks:
      - {kind: converged, within: 500}
      - {kind: final_frame_near, frame: tip, target: [0.0, 0.0, 2.0], tolerance: 0.01}
      - {kind: max_abs_control, value: {param: effort}, at_least: {param: effort}}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.1}
    figures:
      iterations: {measure: iterations, value: 196}
      tip: {measure: final_frame_distance, frame: tip, target: [0.0, 0.0, 2.0], value: 0.004}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.05}
      fddp_peak: {measure: max_abs_control, value: 42, params: {solver: fddp}}
      fddp_tip: {measure: final_frame, frame: tip, axis: z, value: 1.41, params: {solver: fddp}}
      e10_tip: {measure: final_frame, frame: tip, axis: z, value: 1.62, params: {effort: 10.0}}
      e20_iterations: {measure: iterations, value: 119, params: {effort: 20.0}}
  - title: The hopper, a floating base without a motor
    problem: ../../assets/problems/hopper_hop.yaml
    parameters:
      - name: apex_height
        keys: ["phases[2].costs[0].target[2]"]
        default: 1.05
        min: 0.97
        max: 1.2
        unit: m
        meaning: where the torso should be at the apex knot (it stands at 0.964 m)
    checks:
      - {kind: converged, within: 300}
      - {kind: flight_is_ballistic, tolerance: 0.6}
      - {kind: box2d_agrees, replay: closed_loop, translation: 0.005, joint: 0.05}
    figures:
      nv: {measure: nv, value: 6}
      nu: {measure: nu, value: 3}
      ballistic: {measure: flight_is_ballistic, value: 0.49}
      iterations: {measure: iterations, value: 18}
      box2d: {measure: box2d_agrees, replay: closed_loop, translation: 1.0, value: 0.001}
      apex_iterations: {measure: iterations, value: 21, params: {apex_height: 1.15}}
