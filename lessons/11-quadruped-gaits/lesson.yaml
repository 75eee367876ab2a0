id: 11-quadruped-gaits
title: Quadruped gaits
summary: >-
  Walk, trot, pace and bound are contact sequences: which feet swing together, in which order.
  The gait block writes each one from a name; the solver finds the forces and the motion. Every
  solved gait is judged by its physics: forces inside the true friction cone, the centroidal
  momentum balance, stance feet that do not slip and a body that advances with its feet. Then a
  jump: a flight in which only gravity acts, and a landing impulse.
steps:
  - title: Four gaits from one block
    problem: gait.yaml
    parameters:
      - name: gait
        keys: ["gait.name"]
        choices: [trot, walk, pace, bound]
        default: trot
        unit: ""
        meaning: which feet swing together (trot diagonal pairs, walk one foot at a time, pace the two feet of a side, bound front then hind)
      - name: step_length
        keys: ["gait.step_length"]
        default: 0.08
        min: 0.02
        max: 0.15
        unit: m
        meaning: how far each swing moves its feet forward
      - name: step_height
        keys: ["gait.step_height"]
        default: 0.04
        min: 0.01
        max: 0.1
        unit: m
        meaning: the height of each swing foot's arc at mid-swing
      - name: mu
        keys: ["gait.mu"]
        default: 0.7
        min: 0.2
        max: 1.0
        unit: ""
        meaning: the friction coefficient of the floor in the plan's cones (and in the check of the true cone)
    checks:
      - {kind: converged, within: 200}
      - {kind: forces_unilateral, mu: {param: mu}, tolerance: 0.05}
      - {kind: momentum_balance, tolerance: 0.1}
      - {kind: stance_slip, slip: 0.002}
      - {kind: base_advances, frame: base_link, ratio: 0.9}
    figures:
      nv: {measure: nv, value: 18}
      iterations: {measure: iterations, value: 61}
      walk_iterations: {measure: iterations, value: 38, params: {gait: walk}}
      pace_iterations: {measure: iterations, value: 110, params: {gait: pace}}
      bound_iterations: {measure: iterations, value: 52, params: {gait: bound}}
      advance: {measure: frame_position, knot: -1, frame: base_link, axis: x, value: 0.157}
      walk_advance: {measure: frame_position, knot: -1, frame: base_link, axis: x, value: 0.079, params: {gait: walk}}
      ratio: {measure: base_advances, frame: base_link, value: 0.98}
      cone: {measure: forces_unilateral, mu: 0.7, value: 0.002, compare: at_most}
      slip: {measure: stance_slip, value: 0.0005, text: "0.5", compare: at_most}
      balance: {measure: momentum_balance, value: 0.033}
      pace_balance: {measure: momentum_balance, value: 0.073, params: {gait: pace}}
      low_mu_iterations: {measure: iterations, value: 115, params: {mu: 0.2}}
      low_mu_cone: {measure: forces_unilateral, mu: 0.2, value: 0.031, params: {mu: 0.2}}
      high_balance: {measure: momentum_balance, value: 0.22, params: {step_height: 0.1}}
  - title: A jump
    problem: jump.yaml
    checks:
      - {kind: converged, within: 200}
      - {kind: forces_unilateral, mu: 0.7, tolerance: 0.05}
      - {kind: flight_is_ballistic, tolerance: 0.5}
      - {kind: momentum_balance, tolerance: 0.1}
      - {kind: stance_slip, slip: 0.002}
      - {kind: base_advances, frame: base_link, ratio: 0.9}
    figures:
      iterations: {measure: iterations, value: 38}
      ballistic: {measure: flight_is_ballistic, value: 0.23}
      com_z0: {measure: com_position, knot: 0, axis: z, value: 0.224}
      com_apex: {measure: com_position, knot: 37, axis: z, value: 0.25}
      advance: {measure: frame_position, knot: -1, frame: base_link, axis: x, value: 0.100}
      balance: {measure: momentum_balance, value: 0.076}
