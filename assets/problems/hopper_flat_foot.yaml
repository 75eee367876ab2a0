# Planar hopper standing on two points of its flat foot, heel (x = -0.05 m) and toe (0.15 m)
# (lesson 06). Two planar contacts on one rigid body are 4 rows for the foot's 3 degrees of
# freedom: J has rank 3, the Delassus matrix J M⁻¹ Jᵀ is singular, and the horizontal forces of
# heel and toe are determined only in their sum (an equal and opposite pair squeezes the floor
# without moving anything). The phase's damping μ solves (J M⁻¹ Jᵀ + μ I) λ = … instead: for small μ
# the minimum-norm split (equal horizontal forces), at the price of an O(μ) violation of the
# constraint. Without damping the contact solve fails at every knot, the knots fall freely (initial
# ‖ffeas‖ 8.7) and fddp gives up. The standing posture of the SRDF (centre of mass x = 0.0209 m,
# between heel and toe) stands still on two points. Costs as hopper_stand.yaml, a cone per point.
#
# Result (`build/bin/sandbox solve assets/problems/hopper_flat_foot.yaml --box2d`): damping 1e-6:
# converged in 2 iterations; Box2D (two circles, closed loop) within 2.1e-4 rad; its per-point forces
# differ from ours by up to 10 N (Box2D splits the horizontal forces its own way), their total by
# far less.
robot: {urdf: ../robots/planar_hopper.urdf, srdf: ../robots/planar_hopper.srdf, root: planar}
horizon: {knots: 40, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3], v: zero}
phases:
  - knots: 40
    dynamics: contact
    damping: 1.0e-6
    contacts: [{frame: heel, type: planar, gains: [0, 50]}, {frame: toe, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: heel, mu: 0.8, weight: 1000.0, stage: running}
      - {type: friction_cone, frame: toe, mu: 0.8, weight: 1000.0, stage: running}
costs:
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [1, 1, 100, 1, 1, 1, 1, 1, 1, 1, 1, 1], weight: 1.0, stage: running}
  - {type: control, weight: 1.0e-5, stage: running}
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [1, 1, 100, 1, 1, 1, 10, 10, 10, 10, 10, 10], weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 60, initial_guess: quasi_static, stop: 1.0e-9}
output: {frames: [heel, toe, torso]}
