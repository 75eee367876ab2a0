id: 09-biped-walk
title: A planar biped walks
summary: >-
  A contact sequence written as ten lines (the gait block): double support, a swing on an arc, a
  touch-down with its impulse, the other foot. The walker's flat feet (heel and toe) against point
  feet, and Box2D walking the plan with its own unilateral contacts: how far the torso gets and
  whether a stance foot slips.
steps:
  - title: Four steps on flat feet
    problem: ../../assets/problems/biped_walk.yaml
    parameters:
      - name: step_height
        keys: ["gait.step_height"]
        default: 0.04
        min: 0.01
        max: 0.1
        unit: m
        meaning: the height of each swing foot's arc at mid-swing
      - name: mu
        keys: ["gait.mu"]
        default: 0.8
        min: 0.2
        max: 1.0
        unit: ""
        meaning: the friction coefficient of the floor, in the plan's cones and in Box2D
    checks:
      - {kind: converged, within: 300}
      - {kind: forces_unilateral, mu: {param: mu}, tolerance: 0.01}
      - {kind: box2d_advances, frame: torso, ratio: 0.8}
      - {kind: box2d_stance_slip, slip: 0.01}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.05}
      - {kind: momentum_balance, tolerance: 0.05}
    figures:
      nv: {measure: nv, value: 9}
      iterations: {measure: iterations, value: 111}
      advance: {measure: frame_position, knot: -1, frame: torso, axis: x, value: 0.300}
      ratio: {measure: box2d_advances, frame: torso, value: 0.9996}
      slip: {measure: box2d_stance_slip, value: 0.0003}
      joint: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.0097}
      open_loop: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 10, compare: at_least}
      kkt_rank: {measure: kkt_rank, knot: 5, value: 6}
      kkt_rows: {measure: kkt_rows, knot: 5, value: 8}
      low_mu_ratio: {measure: box2d_advances, frame: torso, value: 1, params: {mu: 0.3}}
      low_mu_slip: {measure: box2d_stance_slip, value: 0.00035, params: {mu: 0.3}}
  - title: Point feet
    problem: ../../assets/problems/biped_walk_point_feet.yaml
    checks:
      - {kind: converged, within: 300}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: box2d_advances, frame: torso, ratio: 0.8}
      - {kind: box2d_stance_slip, slip: 0.01}
      - {kind: momentum_balance, tolerance: 0.05}
    figures:
      nv: {measure: nv, value: 7}
      iterations: {measure: iterations, value: 52}
      advance: {measure: frame_position, knot: -1, frame: torso, axis: x, value: 0.252}
      ratio: {measure: box2d_advances, frame: torso, value: 0.988}
      slip: {measure: box2d_stance_slip, value: 0.0021}
