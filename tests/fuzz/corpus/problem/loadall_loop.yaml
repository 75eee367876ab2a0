# Planar hopper dropped from rest, its sole 49.05 mm above the ground (root z 1.013319 m, the SRDF's
# standing joint angles), with no torque at all (lesson 07, an impact). In free fall every body
# falls alike, so the joints stay still and the whole robot arrives with v_z = -g t = -0.981 m/s
# at t = 0.1 s, knot 10, where the sole touches z = 0 exactly (RK4 is exact for a constant
# acceleration). The second phase adds the contact on foot_contact, so an impulse knot comes
# first: M (v⁺ − v⁻) = J_cᵀ Λ, J_c v⁺ = 0 (a plastic impact, e = 0). The joints are free: only
# what the f� − v⁻) = J_cᵀ Λ, J_c v⁺ = 0 (a plastic impact, e = 0). The joints are free: only
# what the foot's constraint needs stops, the rest falls on (the torso slows by 1 %) and the leg
# starts to fold. One contact knot follows the impact: a passive leg folding on a point foot pushes
# it sideways, |f_x| / f_z = 0.69 at knot 11 and 1.06 at knot 12, beyond any floor's friction
# (mu 0.8), so the problem ends before the foot would have to slide. The only cost is the price of torque, so the
# rollout with u = 0 is the optimum (0 iterations) and the trajectory is the passive motion.
#
# Result (`build/bin/sandbox solve assets/problems/hopper_drop.yaml --box2d`): Box2D's first
# contact impulse (-0.165, 0.675) N·s agrees with ours within 0.006 N·s, open loop and closed loop.
, an impact). In free fall every body
# falls alike, so the joints stay still and the whole robot arrives with v_z = -g t = -0.981 m/s
# at t = 0.1 s, knot 10, where the sole touches z = 0 exactly (RK4 is exact for a constant
# acceleration). The second phase adds the contact on foot_contact, so an impulse knot comes
# first: M (v⁺ − v⁻) = J_cᵀ Λ, J_c v⁺ = 0 (a plastic impact, e = 0). The joints are free: only
# what the f� − v⁻) = J_cᵀ Λ, J_c v⁺ = 0 (a plastic impact, e = 0). The joints are free: only
# what the foot's constraint needs stops, the rest falls on (the torso slows by 1 %) and , weight: 1.0, stage: running}
solver: {name: fddp, max_iterations: 10, initial_guess: rollout, stop: 1.0e-9}
output: {frames: [foot_contact, torso]}
