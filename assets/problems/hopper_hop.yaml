# Planar hopper, one vertical hop: from standing at rest (the SRDF's `standing` joint angles; the
# SRDF does not set the planar root, so q is written out: root x = 0, z = 0.964269 m, pitch 0, the
# whole sole on z = 0), a 0.35 s contact phase in which the leg dips and pushes off, then free
# flight through the apex and 0.08 s beyond it (the problem ends while the robot falls, before
# touch-down). q = [x, z, cos θ, sin θ, hip, knee, ankle], v = [vx, vz, ω, hip, knee, ankle].
#
# Contact: one planar (x, z) point contact on foot_contact, the centre of the sole, with kd = 50
# to damp the contact velocity drift (with rk4 the sole then stays within 0.1 mm of (0.05, 0)).
# heel + toe together (two planar points of one rigid foot) is rank-deficient (4 rows, 3 foot
# DoF): the contact dynamics come out wrong (initial ‖ffeas‖ 8.7 instead of 0.57), no step is
# accepted until the regularisation is large, and the solve gives up after 9 iterations,
# unconverged (cost 603). A point contact cannot hold a moment, so a cost keeps the foot flat.
#
# Costs, contact phase (knots 0-34):
# - friction_cone on foot_contact, μ = 0.8 (barrier): f_z ≥ 0 and |f_x| ≤ 0.8 f_z. The Box2D
#   mirror takes its friction from this cost.
# - contact_force, reference [0, m g] = [0, 76.518] N (0.01): smooths the force profile; without it
#   f_z dips to 6 N and peaks at 377 N in the last knots, and |f_x|/f_z reaches 0.79 (on the cone).
# - foot frame_rotation to rpy 0 (1e5): the flat foot.
# Flight (knots 35-50): free dynamics; the apex knot 44 (a one-knot phase, so its costs act on that
# knot alone) pulls the torso (the root) to (0, 1.05) (3e5) and v_z to 0 (1e3).
# Global running costs: state (reference standing; weights root x 10, pitch 100, joints 1,
# velocities 0.1; none on root z) to keep the hop vertical and near the posture; control 1e-3;
# foot frame_rotation 1e3 (flat foot in flight too); joint_limits barrier (1e5: it keeps the knee
# off its 0 stop when the leg extends; the Box2D mirror then enforces the URDF limits too);
# torque_limits barrier with box-fddp (hip, knee 60 N·m, ankle 20 N·m). Terminal: state towards
# standing (10; no weight on root z or v_z: the robot is falling at the end).
#
# Result (`build/bin/sandbox solve assets/problems/hopper_hop.yaml --box2d`): converged in 18
# box-fddp iterations (0.2 s), cost 6.1589. Apex at knot 43 (t = 0.43 s): root z = 1.0303 m, a
# rise of 66.1 mm above standing (the apex target, 1.05 m, trades against the force and posture
# costs). Physically valid: contact force f_z in [47, 145] N (never lifts), |f_x|/f_z ≤ 0.27 < μ
# = 0.8; max |τ| = 40.2 / 23.9 / 9.2 N·m (hip/knee/ankle) within 60 / 60 / 20; joints inside
# their limits (knee ≥ 0.03 rad). The foot is flat within mm: at lift-off the toe dips 3.1 mm
# below z = 0 (one knot), the heel 0.5 mm; in flight the sole stays ≥ 1.4 mm above the ground.
# Box2D closed loop: root_z deviation max 1.1 mm (1.7 % of the 66.1 mm rise), the replay's own
# apex rise 65.7 mm; joints within 9e-3 rad, contact force within 3 N of ours until the last two
# contact knots (16 N there). Open loop: root_z off by 80 mm at the end.
robot: {urdf: ../robots/planar_hopper.urdf, srdf: ../robots/planar_hopper.srdf, root: planar}
horizon: {knots: 51, dt: 0.01, integrator: rk4}
initial_state: {q: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3], v: zero}
phases:
  - knots: 35                                                   # push-off, t = 0 .. 0.35 s
    dynamics: contact
    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]
    costs:
      - {type: friction_cone, frame: foot_contact, mu: 0.8, weight: 1000.0, stage: running}
      - {type: contact_force, frame: foot_contact, reference: [0, 76.518], weight: 0.01, stage: running}
      - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 100000.0, stage: running}
  - {knots: 9, dynamics: free}                                  # flight up
  - knots: 1                                                    # the apex knot (44)
    dynamics: free
    costs:
      - {type: frame_translation, frame: torso, target: [0, 0, 1.05], weights: [1, 0, 1], weight: 300000.0, stage: running}
      - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0], weight: 1000.0, stage: running}
  - {knots: 6, dynamics: free}                                  # past the apex
costs:
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [10, 0, 100, 1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
  - {type: frame_rotation, frame: foot, target: {rpy: [0, 0, 0]}, weight: 1000.0, stage: running}
  - {type: joint_limits, weight: 100000.0, stage: running}
  - {type: torque_limits, weight: 1000.0, stage: running}
  - {type: state, reference: [0, 0.964269, 1, 0, -0.3, 0.6, -0.3, 0, 0, 0, 0, 0, 0], weights: [10, 0, 100, 1, 1, 1, 1, 0, 1, 1, 1, 1], weight: 10.0, stage: terminal}
solver: {name: box-fddp, max_iterations: 300, initial_guess: quasi_static, stop: 1.0e-6}
output: {frames: [foot_contact, toe, heel]}
