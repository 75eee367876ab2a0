<?xml version="1.0"?>
<!--
  Acrobot: two rods in series hanging from a fixed pivot, both hinges about y; only the elbow
  (joint2) has a motor: the shoulder (joint1) is passive, so a problem declares it with
  robot.actuation.unactuated: [joint1] (its effort limit is only nominal). Unequal links:
  upper 0.9 m / 1 kg, lower 1.1 m / 1.2 kg. Zero configuration hangs straight down; both links
  up is q = [pi, 0], the tip then 2.0 m above the pivot. Intended root: fixed.
  Hand-written for the mcop sandbox (not derived from any published robot file).
  Units SI, z up. Every shape appears as visual and as identical collision; each inertial is
  computed from the shapes' closed-form inertias (see comments).
-->
<robot name="acrobot">
  <material name="steel"><color rgba="0.6 0.62 0.66 1"/></material>
  <material name="green"><color rgba="0.2 0.6 0.3 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>

  <!-- fixed base -->
  <link name="base">
    <!-- pivot block: box 0.06 x 0.2 x 0.06 m, 0.5 kg: I = m/12 (b^2+c^2), m/12 (a^2+c^2), m/12 (a^2+b^2) -->
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001816666667" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.001816666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
    </collision>
  </link>

  <!-- shoulder hinge about +y: passive (no motor); effort limit nominal -->
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.28318530718" upper="6.28318530718" velocity="15" effort="1"/>
  </joint>

  <!-- upper rod, COM (0,0,-0.45) -->
  <link name="link1">
    <!-- upper rod: cylinder r=0.03 h=0.9 m, 1 kg: I_across = m (3r^2+h^2)/12 = 0.067725, I_axis = m r^2/2 = 0.00045 -->
    <inertial>
      <origin xyz="0 0 -0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.067725" ixy="0" ixz="0" iyy="0.067725" iyz="0" izz="0.00045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.45" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.9"/></geometry>
      <material name="green"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.45" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.9"/></geometry>
    </collision>
  </link>

  <!-- elbow hinge about +y at the end of link1: the only motor -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 -0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.28318530718" upper="6.28318530718" velocity="20" effort="20"/>
  </joint>

  <!-- lower rod, COM (0,0,-0.55) -->
  <link name="link2">
    <!-- lower rod: cylinder r=0.025 h=1.1 m, 1.2 kg: I_across = m (3r^2+h^2)/12 = 0.1211875, I_axis = m r^2/2 = 0.000375 -->
    <inertial>
      <origin xyz="0 0 -0.55" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.1211875" ixy="0" ixz="0" iyy="0.1211875" iyz="0" izz="0.000375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.55" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="1.1"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.55" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="1.1"/></geometry>
    </collision>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0 0 -1.1" rpy="0 0 0"/>
  </joint>

  <!-- frame at the end of link2 (no inertial) -->
  <link name="tip"/>
</robot>
