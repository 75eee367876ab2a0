robot: {urdf: ../robots/planar_hopper.urdf, root: planar}
horizon: {knots: 3, dt: 0.02}
formulation: single
phases:
  - {knots: 3, dynamics: contact, contacts: [{frame: foot_contact, type: planar}], costs: [{type: friction_cone, frame: foot_contact, mu: 0.8}]}
costs: [{type: control, weight: 0.1}]
