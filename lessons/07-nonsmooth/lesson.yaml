id: 07-nonsmooth
title: "Nonsmooth dynamics: contact is unilateral"
summary: >-
  A contact that begins is an impact: the velocities jump at one instant, M (v⁺ − v⁻) = J_cᵀ Λ,
  checked against Box2D's impulse. A contact that holds is a constraint our dynamics enforce
  both ways: a plan may pull on the floor, which a real floor (and Box2D) cannot; the friction-cone
  costs keep it pushing. Then a whole hop: take-off, flight, landing.
steps:
  - title: An impact
    problem: ../../assets/problems/hopper_drop.yaml
    view: {panel: kkt, knot: 10}
    checks:
      - {kind: gauss_principle, tolerance: 1.0e-8}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: box2d_agrees, replay: open_loop, impulse: 0.02, joint: 0.02}
    figures:
      iterations: {measure: iterations, value: 0}
      vz_before: {measure: frame_velocity, knot: 10, frame: torso, axis: z, value: -0.981}
      vz_after: {measure: frame_velocity, knot: 11, frame: torso, axis: z, value: -0.970}
      foot_before: {measure: frame_velocity, knot: 10, frame: foot_contact, axis: z, value: -0.981}
      foot_after: {measure: frame_velocity, knot: 11, frame: foot_contact, axis: z, value: 0.0, tolerance: 1.0e-9}
      impulse_z: {measure: contact_force, knot: 10, frame: foot_contact, axis: z, value: 0.669}
      impulse_x: {measure: contact_force, knot: 10, frame: foot_contact, axis: x, value: -0.16}
      gauss: {measure: gauss_principle, value: 1.0e-11, compare: at_most, text: "10⁻¹¹"}
      box2d: {measure: box2d_agrees, replay: open_loop, impulse: 1.0, value: 0.006}
      ratio_x: {measure: contact_force, knot: 11, frame: foot_contact, axis: x, value: 1.16}
      ratio_z: {measure: contact_force, knot: 11, frame: foot_contact, axis: z, value: 1.69}
  - title: A plan that pulls on the floor
    problem: ../../assets/problems/hopper_crouch.yaml
    parameters:
      - name: cone_weight
        keys: ["phases[0].costs[0].weight", "phases[1].costs[0].weight", "phases[2].costs[0].weight"]
        default: 1000.0
        min: 0.0
        max: 10000.0
        unit: ""
        meaning: weight of the friction-cone barrier (f_z ≥ 0, |f_x| ≤ μ f_z); 0 lets the plan pull
    checks:
      - {kind: converged, within: 300}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.02}
    figures:
      iterations: {measure: iterations, value: 194}
      violation: {measure: forces_unilateral, mu: 0.8, value: 1.0e-3, compare: at_most, text: "10⁻³"}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.0076}
      torso: {measure: frame_position, knot: 10, frame: torso, axis: z, value: 0.906}
      free_iterations: {measure: iterations, value: 5, params: {cone_weight: 0.0}}
      free_pull: {measure: contact_force, knot: 0, frame: foot_contact, axis: z, value: -472, params: {cone_weight: 0.0}}
      free_torso: {measure: frame_position, knot: 10, frame: torso, axis: z, value: 0.861, params: {cone_weight: 0.0}}
      free_box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 1.2, params: {cone_weight: 0.0}}
  - title: Take-off, flight, landing
    problem: ../../assets/problems/hopper_hop_land.yaml
    parameters:
      - name: apex_height
        keys: ["phases[2].costs[0].target[2]"]
        default: 1.05
        min: 0.98
        max: 1.1
        unit: m
        meaning: where the torso should be at the apex knot 44 (it stands at 0.964 m)
    checks:
      - {kind: converged, within: 300}
      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}
      - {kind: flight_is_ballistic, tolerance: 0.6}
      - {kind: momentum_balance, tolerance: 0.25}
      - {kind: box2d_agrees, replay: closed_loop, joint: 0.05, translation: 0.01}
    figures:
      iterations: {measure: iterations, value: 17}
      apex: {measure: frame_position, knot: 44, frame: torso, axis: z, value: 1.034}
      foot_down: {measure: frame_velocity, knot: 55, frame: foot_contact, axis: z, value: -1.16}
      impulse: {measure: contact_force, knot: 55, frame: foot_contact, axis: z, value: 0.586}
      box2d: {measure: box2d_agrees, replay: closed_loop, joint: 1.0, value: 0.018}
      box2d_z: {measure: box2d_agrees, replay: closed_loop, translation: 1.0, value: 0.0023}
      high_apex: {measure: frame_position, knot: 44, frame: torso, axis: z, value: 1.048, params: {apex_height: 1.1}}
