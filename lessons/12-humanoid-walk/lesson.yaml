id: 12-humanoid-walk
title: A humanoid walks
summary: >-
  A 25-dof humanoid on two flat soles: each sole's whole wrench (force, centre of pressure, yaw
  torque) inside its contact wrench cone, motors limited by Box-FDDP, joints by a barrier. Then
  the angular momentum a walk generates, the centroidal-momentum cost that asks for none, and who
  cancels it: the torso, the arms, or the floor.
steps:
  - title: Walking on two soles
    problem: walk.yaml
    parameters:
      - name: torque_limit
        keys: ["robot.actuation.effort[0]", "robot.actuation.effort[1]", "robot.actuation.effort[2]", "robot.actuation.effort[3]", "robot.actuation.effort[4]", "robot.actuation.effort[5]", "robot.actuation.effort[6]", "robot.actuation.effort[7]", "robot.actuation.effort[8]", "robot.actuation.effort[9]", "robot.actuation.effort[10]", "robot.actuation.effort[11]", "robot.actuation.effort[12]", "robot.actuation.effort[13]", "robot.actuation.effort[14]", "robot.actuation.effort[15]", "robot.actuation.effort[16]", "robot.actuation.effort[17]", "robot.actuation.effort[18]"]
        default: 40
        min: 25
        max: 250
        unit: N·m
        meaning: the limit of every motor (Box-FDDP keeps each torque within it)
      - name: mu
        keys: ["gait.mu"]
        default: 0.7
        min: 0.3
        max: 1.0
        unit: ""
        meaning: the friction coefficient of the floor in the soles' wrench cones (and in the checks)
      - name: step_length
        keys: ["gait.step_length"]
        default: 0.2
        min: 0.05
        max: 0.3
        unit: m
        meaning: how far each step moves its foot
    checks:
      - {kind: converged, within: 300}
      - {kind: forces_unilateral, mu: {param: mu}, tolerance: 0.5}
      - {kind: sole_wrench_inside, mu: {param: mu}, half_lengths: [0.11, 0.06], tolerance: 0.5}
      - {kind: max_abs_control, value: {param: torque_limit}, at_least: {param: torque_limit}}
      - {kind: within_limits, tolerance: 1.0e-6}
      - {kind: sole_flat, angle: 0.02}
      - {kind: momentum_balance, tolerance: 0.1}
      - {kind: stance_slip, slip: 0.002}
      - {kind: base_advances, frame: pelvis, ratio: 0.9}
    figures:
      nv: {measure: nv, value: 25}
      nu: {measure: nu, value: 19}
      iterations: {measure: iterations, value: 53}
      advance: {measure: frame_position, knot: -1, frame: pelvis, axis: x, value: 0.39}
      sole: {measure: sole_wrench_inside, mu: 0.7, half_lengths: [0.11, 0.06], value: 0.1, compare: at_most}
      balance: {measure: momentum_balance, value: 0.020}
      flat: {measure: sole_flat, value: 0.001, compare: at_most}
      strong_iterations: {measure: iterations, value: 20, params: {torque_limit: 250}}
      strong_torque: {measure: max_abs_control, value: 66, params: {torque_limit: 250}}
  - title: Angular momentum
    problem: walk.yaml
    parameters:
      - name: momentum_weight
        keys: ["costs[3].weight"]
        default: 100
        min: 0
        max: 1000
        unit: ""
        meaning: the weight of the cost on L_z, the angular momentum about the vertical through the centre of mass
      - name: torso_weight
        keys: ["costs[0].weights[18]"]
        default: 1
        min: 0.01
        max: 10000
        unit: ""
        meaning: the posture weight of the torso's yaw joint (10000 holds it still)
      - name: arm_weight
        keys: ["costs[0].weights[19]", "costs[0].weights[20]", "costs[0].weights[21]", "costs[0].weights[22]", "costs[0].weights[23]", "costs[0].weights[24]"]
        default: 1
        min: 0.01
        max: 10000
        unit: ""
        meaning: the posture weight of the six arm joints (10000 holds them still)
    checks:
      - {kind: converged, within: 300}
      - {kind: momentum_peak_below, component: lz, value: 0.1}
      - {kind: sole_wrench_inside, mu: 0.7, half_lengths: [0.11, 0.06], tolerance: 0.5}
      - {kind: sole_flat, angle: 0.02}
      - {kind: within_limits, tolerance: 1.0e-6}
      - {kind: momentum_balance, tolerance: 0.1}
    figures:
      lz: {measure: momentum_peak_below, component: lz, value: 0.021}
      torso: {measure: joint_range, joint: torso_yaw, value: 0.165, tolerance: 0.002}
      shoulder: {measure: joint_range, joint: left_shoulder_pitch, value: 0.043}
      yaw: {measure: sole_yaw_peak, value: 9.1, tolerance: 0.1}
      free_lz: {measure: momentum_peak_below, component: lz, value: 0.42, params: {momentum_weight: 0}}
      free_torso: {measure: joint_range, joint: torso_yaw, value: 0.012, params: {momentum_weight: 0}}
      free_shoulder: {measure: joint_range, joint: left_shoulder_pitch, value: 0.016, params: {momentum_weight: 0}}
      free_yaw: {measure: sole_yaw_peak, value: 15.9, tolerance: 0.1, params: {momentum_weight: 0}}
      arms_lz: {measure: momentum_peak_below, component: lz, value: 0.027, params: {torso_weight: 10000}}
      arms_shoulder: {measure: joint_range, joint: left_shoulder_pitch, value: 0.102, params: {torso_weight: 10000}}
      locked_lz: {measure: momentum_peak_below, component: lz, value: 0.035, params: {torso_weight: 10000, arm_weight: 10000}}
