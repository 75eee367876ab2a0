<?xml version="1.0"?>
<!--
  Double pendulum with unequal links and offset centres of mass, for the Box2D cross-checks:
  upper link 0.8 m (a rod plus a block 6 cm to +x), lower link 0.5 m (a rod plus a tip ball 3 cm
  to -x), both hinges about +y. The centres of mass lie off the links' axes, so a mistake in the
  x-z mapping (a sign of x or of the angle) changes the motion. Zero configuration hangs down.
  Intended root: fixed. Hand-written for the mcop sandbox (not derived from any published file).
  Units SI, z up. Every shape appears as visual and as identical collision; each inertial is the
  sum of its shapes' closed-form inertias moved to the common COM (parallel axes), see comments.
-->
<robot name="offset_pendulum">
  <material name="steel"><color rgba="0.6 0.62 0.66 1"/></material>
  <material name="blue"><color rgba="0.15 0.35 0.85 1"/></material>
  <material name="red"><color rgba="0.85 0.2 0.15 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.1 1"/></material>

  <!-- fixed base: box 0.06 x 0.2 x 0.06 m, 0.5 kg (welded to the world: no mass in the model) -->
  <link name="base">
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

  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.28318530718" upper="6.28318530718" velocity="20" effort="30"/>
  </joint>

  <!-- upper link: rod (cylinder r 0.025, 0.8 m, 1.2 kg, centre (0,0,-0.4)) + block (box
       0.08 x 0.06 x 0.08, 0.5 kg, centre (0.06,0,-0.25)); m = 1.7 kg, COM (0.017647, 0, -0.355882) -->
  <link name="link1">
    <inertial>
      <origin xyz="0.017647058824 0 -0.355882352941" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.072545343137" ixy="0" ixz="-0.003176470588" iyy="0.073932598039" iyz="0"
               izz="0.002062254902"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.8"/></geometry>
      <material name="blue"/>
    </visual>
    <visual>
      <origin xyz="0.06 0 -0.25" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.08"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.8"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06 0 -0.25" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.08"/></geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 -0.8" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.28318530718" upper="6.28318530718" velocity="20" effort="30"/>
  </joint>

  <!-- lower link: rod (cylinder r 0.02, 0.5 m, 0.6 kg, centre (0,0,-0.25)) + tip ball (sphere
       r 0.04, 0.4 kg, centre (-0.03,0,-0.5)); m = 1.0 kg, COM (-0.012, 0, -0.35) -->
  <link name="link2">
    <inertial>
      <origin xyz="-0.012 0 -0.35" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.027816" ixy="0" ixz="-0.0018" iyy="0.028032" iyz="0" izz="0.000592"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
      <material name="red"/>
    </visual>
    <visual>
      <origin xyz="-0.03 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.03 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
