id: 08-formulations
title: Single and hierarchical formulations
summary: >-
  One hopper task solved two ways. Hierarchical: the contact dynamics (Gauss's principle, the KKT
  system) nested in every knot, so every iterate is physically consistent. Single: the contact
  forces are decision variables, the foot is held by a constraint of the optimisation, and the
  iterates become physical only when the solver has converged.
steps:
  - title: One squat, two formulations
    problem: hopper_squat.yaml
    view: {panel: compare, params: {formulation: single}}
    parameters:
      - name: formulation
        keys: ["formulation"]
        choices: [hierarchical, single]
        default: hierarchical
        unit: ""
        meaning: how the contact physics enters the problem (KKT dynamics in each knot, or forces as controls and the foot held by the optimisation)
      - name: integrator
        keys: ["horizon.integrator"]
        choices: [rk4, euler]
        default: rk4
        unit: ""
        meaning: how the dynamics are integrated between knots (20 ms)
    checks:
      - {kind: converged, within: 500}
      - {kind: physically_consistent, tolerance: 2.0e-4, every_iterate: 1}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: same_motion_as_compare, tolerance: 0.05}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.01}
    figures:
      iterations: {measure: iterations, value: 5}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.0020}
      single_box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.0021, params: {formulation: single}}
      drift: {measure: max_consistency, value: 3.0e-5, tolerance: 2.0e-6, text: "0.03"}
      cost: {measure: cost, value: 4.535}
      gap: {measure: motion_gap_to_compare, value: 0.0089}
      single_iterations: {measure: iterations, value: 36, params: {formulation: single}}
      single_rounds: {measure: outer_rounds, value: 7, params: {formulation: single}}
      single_drift: {measure: max_consistency, value: 0.054, params: {formulation: single}}
      single_cost: {measure: cost, value: 4.619, params: {formulation: single}}
      euler_drift: {measure: max_consistency, value: 0.0039, params: {integrator: euler}}
  - title: The single formulation, round by round
    problem: hopper_squat.yaml
    view: {panel: compare, params: {formulation: hierarchical}}
    parameters:
      - name: formulation
        keys: ["formulation"]
        choices: [single, hierarchical]
        default: single
        unit: ""
        meaning: how the contact physics enters the problem
      - name: penalty
        keys: ["single.penalty"]
        default: 1000.0
        min: 10.0
        max: 1.0e7
        unit: ""
        meaning: the first penalty ρ of the augmented Lagrangian ρ/2 ‖h + y/ρ‖² (h in m)
      - name: growth
        keys: ["single.growth"]
        default: 10.0
        min: 1.0
        max: 100.0
        unit: ""
        meaning: how much ρ grows after a round that did not divide the violation by 4
    checks:
      - {kind: converged, within: 500}
      - {kind: inconsistent_iterates, tolerance: 1.0e-3, at_least: 10}
      - {kind: physically_consistent, tolerance: 2.0e-4}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: same_motion_as_compare, tolerance: 0.05}
    figures:
      iterations: {measure: iterations, value: 36}
      rounds: {measure: outer_rounds, value: 7}
      inconsistent: {measure: inconsistent_iterates, at_least: 1, value: 23}
      first: {measure: consistency, iterate: 1, value: 0.043}
      final: {measure: consistency, iterate: -1, value: 1.0e-4, compare: at_most, text: "0.1"}
      gap: {measure: motion_gap_to_compare, value: 0.0089}
      stiff_iterations: {measure: iterations, value: 16, params: {penalty: 1000000.0}}
      stiff_drift: {measure: max_consistency, value: 0.0042, params: {penalty: 1000000.0}}
      stiff_cost: {measure: cost, value: 4.6197, params: {penalty: 1000000.0}}
      slow_iterations: {measure: iterations, value: 41, params: {growth: 4.0}}
