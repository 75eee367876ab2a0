id: 10-floating-base
title: "A floating base on SE(3)"
summary: >-
  The quadruped's base is a free flyer: its configuration lives on SE(3) (a position and a unit
  quaternion, q = [x y z qx qy qz qw]) and its velocity is a twist in the base's own frame. The
  state's difference x ⊖ x_ref is taken in the tangent space; subtracting the quaternion's numbers
  instead turns the base the long way round. Then the base stands on four 3D contacts and shifts
  its centre of mass over the support polygon, moved only by the contact forces.
steps:
  - title: Turning on SE(3)
    problem: turn.yaml
    parameters:
      - name: difference
        keys: ["costs[2].difference"]
        choices: [tangent, naive]
        default: tangent
        unit: ""
        meaning: how the terminal cost measures the state's distance to its target (x ⊖ x_ref in the tangent space, or the coordinates subtracted)
    checks:
      - {kind: converged, within: 200}
    figures:
      iterations: {measure: iterations, value: 7}
      turn: {measure: frame_yaw_turn, frame: base_link, value: 2.9668, tolerance: 1.0e-3}
      naive_turn: {measure: frame_yaw_turn, frame: base_link, value: -3.3148, tolerance: 1.0e-3, params: {difference: naive}}
      naive_iterations: {measure: iterations, value: 6, params: {difference: naive}}
  - title: The centre of mass over four feet
    problem: com_shift.yaml
    checks:
      - {kind: converged, within: 200}
      - {kind: forces_unilateral, mu: 0.7, tolerance: 0.01}
      - {kind: momentum_balance, tolerance: 0.05}
      - {kind: com_in_support, margin: 0.05}
      - {kind: com_in_support, frames: "FL_FOOT FR_FOOT HL_FOOT", knot: -1, margin: 0.0}
    figures:
      iterations: {measure: iterations, value: 43}
      com_x0: {measure: com_position, knot: 0, axis: x, value: -0.0161}
      com_x: {measure: com_position, knot: -1, axis: x, value: 0.044, tolerance: 1.0e-3}
      com_y: {measure: com_position, knot: -1, axis: y, value: 0.059, tolerance: 1.0e-3}
      margin: {measure: support_margin, value: 0.126}
      triangle: {measure: support_margin, frames: "FL_FOOT FR_FOOT HL_FOOT", knot: -1, value: 0.073}
      balance: {measure: momentum_balance, value: 0.0011}
