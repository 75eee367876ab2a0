id: 06-gauss-kkt
title: Gauss's principle and the KKT matrix
summary: >-
  Contact as a constraint on the acceleration: v̇ is the free acceleration projected in the metric
  of M onto J v̇ + J̇ v = 0, solved as the KKT system of eq. 11 with the unknown [v̇; −λ]. A hopper
  standing on one point, then on two points of one foot (a singular Delassus matrix and what damping
  does to it), then a four-bar linkage whose loop closure is the same constraint between two of the
  robot's own frames.
steps:
  - title: Standing on one point
    problem: ../../assets/problems/hopper_stand.yaml
    view: {panel: kkt, knot: 20}
    parameters:
      - name: lean
        keys: ["phases[0].costs[1].target[0]"]
        default: 0.014329
        min: -0.03
        max: 0.06
        unit: m
        meaning: where the centre of mass should be, along x (the foot is at 0.014329 m)
    checks:
      - {kind: converged, within: 50}
      - {kind: gauss_principle, tolerance: 1.0e-8}
      - {kind: contacts_carry_weight, tolerance: 0.1}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.01, force: 3.0}
    figures:
      nv: {measure: nv, value: 6}
      rows: {measure: kkt_rows, knot: 20, value: 2}
      weight: {measure: weight, value: 76.52}
      fz: {measure: contact_force, knot: 20, frame: foot_contact, axis: z, value: 76.52}
      fx: {measure: contact_force, knot: 20, frame: foot_contact, axis: x, value: 0.0, tolerance: 0.01}
      iterations: {measure: iterations, value: 1}
      residual: {measure: kkt_residual, knot: 20, value: 1.0e-12, compare: at_most, text: "10⁻¹²"}
      gauss: {measure: gauss_principle, value: 1.0e-11, compare: at_most, text: "10⁻¹¹"}
      box2d_force: {measure: box2d_agrees, replay: closed_loop, force: 1.0, value: 2.5}
      weight_error: {measure: contacts_carry_weight, value: 0.01}
      lean_fx: {measure: contact_force, knot: 0, frame: foot_contact, axis: x, value: 26, params: {lean: 0.04}}
      lean_weight: {measure: contacts_carry_weight, value: 43, params: {lean: 0.04}}
  - title: Two points on one foot
    problem: ../../assets/problems/hopper_flat_foot.yaml
    view: {panel: kkt, knot: 20}
    parameters:
      - name: damping
        keys: ["phases[0].damping"]
        choices: ["1.0e-6", "1.0e-9", "1.0e-3", "0"]
        default: "1.0e-6"
        unit: ""
        meaning: μ in (J M⁻¹ Jᵀ + μ I) λ = …, the regularisation of the contact solve
    checks:
      - {kind: converged, within: 50}
      - {kind: gauss_principle, tolerance: 1.0e-3}
      - {kind: contacts_carry_weight, tolerance: 0.1}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.01, total_force: 0.5}
    figures:
      rows: {measure: kkt_rows, knot: 20, value: 4}
      rank: {measure: kkt_rank, knot: 20, value: 3}
      min_eig: {measure: delassus_min_eig, knot: 20, value: 1.0e-12, compare: at_most, text: "10⁻¹²"}
      heel_x: {measure: contact_force, knot: 20, frame: heel, axis: x, value: -0.0009, tolerance: 0.0001}
      toe_x: {measure: contact_force, knot: 20, frame: toe, axis: x, value: -0.0009, tolerance: 0.0001}
      heel_z: {measure: contact_force, knot: 20, frame: heel, axis: z, value: 49.4}
      toe_z: {measure: contact_force, knot: 20, frame: toe, axis: z, value: 27.1}
      box2d_force: {measure: box2d_agrees, replay: closed_loop, force: 1.0, value: 8.4}
      box2d_total: {measure: box2d_agrees, replay: closed_loop, total_force: 1.0, value: 0.05}
      initial_gaps: {measure: initial_gaps, value: 2.4e-6}
      gauss_e9: {measure: gauss_principle, value: 3.0e-7, params: {damping: "1.0e-9"}}
      weight_e3: {measure: contacts_carry_weight, value: 0.24, params: {damping: "1.0e-3"}}
      gauss_e3: {measure: gauss_principle, value: 0.33, params: {damping: "1.0e-3"}}
      gauss_e6: {measure: gauss_principle, value: 3.0e-4}
      weight_e6: {measure: contacts_carry_weight, value: 0.011}
      zero_gaps: {measure: initial_gaps, value: 8.7, params: {damping: "0"}}
      zero_converged: {measure: converged, value: 0, params: {damping: "0"}}
  - title: A closed loop, the four-bar linkage
    problem: ../../assets/problems/four_bar_crank.yaml
    view: {panel: kkt, knot: 50}
    parameters:
      - name: loop_kp
        keys: ["robot.loops[0].gains[0]"]
        default: 100.0
        min: 0.0
        max: 2500.0
        unit: 1/s²
        meaning: Baumgarte's position gain, kp in a + kd ṗ + kp p = 0 for the loop's gap p
      - name: loop_kd
        keys: ["robot.loops[0].gains[1]"]
        default: 20.0
        min: 0.0
        max: 100.0
        unit: 1/s
        meaning: Baumgarte's velocity gain kd
      - name: integrator
        keys: ["horizon.integrator"]
        choices: [rk4, euler]
        default: rk4
        unit: ""
        meaning: how each knot integrates v̇ (euler drifts more)
    checks:
      - {kind: converged, within: 100}
      - {kind: loop_closed, tolerance: 1.0e-5}
      - {kind: gauss_principle, tolerance: 1.0e-8}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.01}
    figures:
      nv: {measure: nv, value: 3}
      nu: {measure: nu, value: 1}
      rows: {measure: kkt_rows, knot: 50, value: 2}
      rank: {measure: kkt_rank, knot: 50, value: 2}
      iterations: {measure: iterations, value: 21}
      gap: {measure: loop_gap, value: 1.0e-6, compare: at_most, text: "1 µm"}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.0015}
      open_loop: {measure: box2d_agrees, replay: open_loop, joint: 1.0, value: 0.025}
      nogain_gap: {measure: loop_gap, value: 6.6e-6, params: {loop_kp: 0.0, loop_kd: 0.0}}
      euler_gap: {measure: loop_gap, value: 7.5e-3, params: {loop_kp: 0.0, loop_kd: 0.0, integrator: euler}}
      euler_gain_gap: {measure: loop_gap, value: 7.1e-3, params: {integrator: euler}}
      euler_stiff_gap: {measure: loop_gap, value: 2.6e-3, params: {integrator: euler, loop_kp: 2500.0, loop_kd: 100.0}}
