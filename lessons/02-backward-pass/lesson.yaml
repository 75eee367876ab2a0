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
