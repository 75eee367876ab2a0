<?xml version="1.0"?>
<!--
  Four-bar linkage in the x–z plane: a crank (0.3 m) and a rocker (0.6 m) hinged to the ground
  0.7 m apart, joined by a coupler (0.8 m). A URDF is a tree, so the chain is written open: the
  ground carries the crank, the crank carries the coupler, the ground carries the rocker; the loop
  is closed by the problem file (robot.loops: coupler_end on rocker_end, a point-on-point
  constraint, the notes' J_e λ_e). Grashof: 0.3 + 0.8 ≤ 0.6 + 0.7, so the crank turns fully
  (crank-rocker). One degree of freedom: nv = 3 joints − 2 loop rows.
  Each bar lies along its joint frame's +x axis; angle θ about +y turns +x toward −z, so a bar at
  θ points along (cos θ, −sin θ) in (x, z). Assembled with the crank up (θ1 = −π/2):
  q = [−1.570796326795, 1.188404169350, −1.500371889495] (coupler and rocker meet at
  (0.742220, 0.598513)).
  Intended root: fixed. Hand-written for the mcop sandbox (not derived from any published file).
  Units SI, z up. Every shape appears as visual and as identical collision; each inertial is the
  closed form of its box: I = m/12 (b²+c², a²+c², a²+b²).
-->
<robot name="four_bar">
  <material name="steel"><color rgba="0.6 0.62 0.66 1"/></material>
  <material name="blue"><color rgba="0.15 0.35 0.85 1"/></material>
  <material name="red"><color rgba="0.85 0.2 0.15 1"/></material>
  <material name="green"><color rgba="0.2 0.65 0.3 1"/></material>

  <!-- ground bar between the two hinges: box 0.7 x 0.06 x 0.04 m, 1 kg, centre (0.35, 0, 0) -->
  <link name="ground">
    <inertial>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000433333333" ixy="0" ixz="0" iyy="0.040966666667" iyz="0" izz="0.041133333333"/>
    </inertial>
    <visual>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.7 0.06 0.04"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.7 0.06 0.04"/></geometry>
    </collision>
  </link>

  <!-- the crank's hinge on the ground, at the origin; the only motor (20 N·m) -->
  <joint name="crank_joint" type="revolute">
    <parent link="ground"/>
    <child link="crank"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-12.566370614359" upper="12.566370614359" velocity="20" effort="20"/>
  </joint>

  <!-- crank: box 0.3 x 0.04 x 0.04 m, 1 kg, centre (0.15, 0, 0) -->
  <link name="crank">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000266666667" ixy="0" ixz="0" iyy="0.007633333333" iyz="0" izz="0.007633333333"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.04"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.04"/></geometry>
    </collision>
  </link>

  <!-- the coupler's hinge at the crank's end (passive) -->
  <joint name="coupler_joint" type="revolute">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-12.566370614359" upper="12.566370614359" velocity="20" effort="20"/>
  </joint>

  <!-- coupler: box 0.8 x 0.04 x 0.04 m, 2 kg, centre (0.4, 0, 0) -->
  <link name="coupler">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.000533333333" ixy="0" ixz="0" iyy="0.106933333333" iyz="0" izz="0.106933333333"/>
    </inertial>
    <visual>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <geometry><box size="0.8 0.04 0.04"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <geometry><box size="0.8 0.04 0.04"/></geometry>
    </collision>
  </link>

  <!-- the coupler's far end: where the loop closes -->
  <joint name="coupler_end_joint" type="fixed">
    <parent link="coupler"/>
    <child link="coupler_end"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
  </joint>
  <link name="coupler_end"/>

  <!-- the rocker's hinge on the ground, 0.7 m from the crank's (passive) -->
  <joint name="rocker_joint" type="revolute">
    <parent link="ground"/>
    <child link="rocker"/>
    <origin xyz="0.7 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-12.566370614359" upper="12.566370614359" velocity="20" effort="20"/>
  </joint>

  <!-- rocker: box 0.6 x 0.04 x 0.04 m, 1.5 kg, centre (0.3, 0, 0) -->
  <link name="rocker">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0452" iyz="0" izz="0.0452"/>
    </inertial>
    <visual>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.04 0.04"/></geometry>
      <material name="green"/>
    </visual>
    <collision>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.04 0.04"/></geometry>
    </collision>
  </link>

  <!-- the rocker's far end: where the loop closes -->
  <joint name="rocker_end_joint" type="fixed">
    <parent link="rocker"/>
    <child link="rocker_end"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
  </joint>
  <link name="rocker_end"/>
</robot>
