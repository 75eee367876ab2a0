<?xml version="1.0"?>
<!--
  Seven-link planar walker: planar_biped.urdf (RABBIT-like torso 12 kg, thighs 6.8 kg, shins
  3.2 kg, 0.4 m segments) with ankles and flat feet (0.8 kg boxes 0.22 x 0.08 x 0.04 m), so that
  a stance foot can hold a moment: its heel and toe frames (x = -0.06 and +0.16 m from the ankle,
  0.05 m below it) are two contact points, and the centre of pressure may lie anywhere between
  them. A point foot (planar_biped) must balance dynamically at every instant; a flat foot lets a
  plan stand still between steps, and lets Box2D's replay hold its stance feet without slipping. Segments are uniform primitives, so
  the leg COMs sit at mid-segment (RABBIT's measured COMs are closer to the
  joints). All joints about +y; legs offset +-0.17 m in y only so they do not
  overlap (y offsets do not change the x-z dynamics). Intended root: planar.
  Hand-written for the mcop sandbox (not derived from any published robot file).
  Units SI, z up. Every shape appears as visual and as identical collision;
  each inertial is computed from the shapes' closed-form inertias (see comments).
-->
<robot name="planar_walker">
  <material name="torso"><color rgba="0.55 0.2 0.2 1"/></material>
  <material name="left"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="right"><color rgba="0.8 0.6 0.2 1"/></material>

  <!-- torso, frame at the hip axis; COM 0.25 m above the hip -->
  <link name="torso">
    <!-- composite inertia: shape inertias rotated into the link frame and
         moved to the common COM with the parallel-axis theorem -->
    <!-- trunk from the hip up 0.6 m: box 0.15 x 0.24 x 0.6 m, 10 kg: I = m/12 (b^2+c^2), ... -->
    <!-- hip motor bar along y: cylinder r=0.05 h=0.24 m, 2 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.50885" ixy="0" ixz="0" iyy="0.47125" iyz="0" izz="0.0776"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><box size="0.15 0.24 0.6"/></geometry>
      <material name="torso"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.05" length="0.24"/></geometry>
      <material name="torso"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><box size="0.15 0.24 0.6"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.05" length="0.24"/></geometry>
    </collision>
  </link>

  <!-- left hip (positive swings the thigh backward) -->
  <joint name="left_hip" type="revolute">
    <parent link="torso"/>
    <child link="left_thigh"/>
    <origin xyz="0 0.17 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="10" effort="150"/>
  </joint>

  <!-- left thigh 0.4 m along -z -->
  <link name="left_thigh">
    <!-- thigh: cylinder r=0.045 h=0.4 m, 6.8 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0.094109166667" ixy="0" ixz="0" iyy="0.094109166667" iyz="0" izz="0.006885"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
      <material name="left"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
    </collision>
  </link>

  <!-- left knee (positive flexes) -->
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shin"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.5" velocity="12" effort="150"/>
  </joint>

  <!-- left shin 0.4 m along -z -->
  <link name="left_shin">
    <!-- shin: cylinder r=0.035 h=0.4 m, 3.2 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.043646666667" ixy="0" ixz="0" iyy="0.043646666667" iyz="0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.4"/></geometry>
      <material name="left"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.4"/></geometry>
    </collision>
  </link>

  <!-- left ankle (positive turns the toe down) -->
  <joint name="left_ankle" type="revolute">
    <parent link="left_shin"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="10" effort="60"/>
  </joint>

  <!-- left flat foot: box 0.22 x 0.08 x 0.04 m, 0.8 kg, centre (0.05, 0, -0.03) below the ankle:
       I = m/12 (b^2+c^2, a^2+c^2, a^2+b^2) -->
  <link name="left_foot">
    <inertial>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000533333333" ixy="0" ixz="0" iyy="0.003333333333" iyz="0" izz="0.003653333333"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.22 0.08 0.04"/></geometry>
      <material name="left"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.22 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_heel_joint" type="fixed">
    <parent link="left_foot"/>
    <child link="left_heel"/>
    <origin xyz="-0.06 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="left_heel"/>
  <joint name="left_toe_joint" type="fixed">
    <parent link="left_foot"/>
    <child link="left_toe"/>
    <origin xyz="0.16 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="left_toe"/>
  <joint name="left_sole_joint" type="fixed">
    <parent link="left_foot"/>
    <child link="left_sole"/>
    <origin xyz="0.05 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="left_sole"/>

  <!-- right hip (positive swings the thigh backward) -->
  <joint name="right_hip" type="revolute">
    <parent link="torso"/>
    <child link="right_thigh"/>
    <origin xyz="0 -0.17 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="10" effort="150"/>
  </joint>

  <!-- right thigh 0.4 m along -z -->
  <link name="right_thigh">
    <!-- thigh: cylinder r=0.045 h=0.4 m, 6.8 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0.094109166667" ixy="0" ixz="0" iyy="0.094109166667" iyz="0" izz="0.006885"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
      <material name="right"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
    </collision>
  </link>

  <!-- right knee (positive flexes) -->
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shin"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.5" velocity="12" effort="150"/>
  </joint>

  <!-- right shin 0.4 m along -z -->
  <link name="right_shin">
    <!-- shin: cylinder r=0.035 h=0.4 m, 3.2 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.043646666667" ixy="0" ixz="0" iyy="0.043646666667" iyz="0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.4"/></geometry>
      <material name="right"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.4"/></geometry>
    </collision>
  </link>

  <!-- right ankle (positive turns the toe down) -->
  <joint name="right_ankle" type="revolute">
    <parent link="right_shin"/>
    <child link="right_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="10" effort="60"/>
  </joint>

  <!-- right flat foot: box 0.22 x 0.08 x 0.04 m, 0.8 kg, centre (0.05, 0, -0.03) below the ankle:
       I = m/12 (b^2+c^2, a^2+c^2, a^2+b^2) -->
  <link name="right_foot">
    <inertial>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000533333333" ixy="0" ixz="0" iyy="0.003333333333" iyz="0" izz="0.003653333333"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.22 0.08 0.04"/></geometry>
      <material name="right"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.22 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_heel_joint" type="fixed">
    <parent link="right_foot"/>
    <child link="right_heel"/>
    <origin xyz="-0.06 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="right_heel"/>
  <joint name="right_toe_joint" type="fixed">
    <parent link="right_foot"/>
    <child link="right_toe"/>
    <origin xyz="0.16 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="right_toe"/>
  <joint name="right_sole_joint" type="fixed">
    <parent link="right_foot"/>
    <child link="right_sole"/>
    <origin xyz="0.05 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="right_sole"/>
</robot>
