id: 06-gauss-kkt
title: t
summary: s
steps:
  - title: One point
    problem: {robot: {urdf: ../../assets/robots/pendulum.urdf}, horizon: {knots: 3, dt: 0.01}}
    parameters: [{name: w, keys: ["horizon.dt"], default: 0.01, min: 0.001, max: 0.1, unit: s, meaning: m}]
    checks: [{kind: converged, within: {param: w}}]
