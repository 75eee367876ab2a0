<?xml version="1.0"?>
<!--
  Seven-joint anthropomorphic arm: shoulder pan (z), lift (y), upper-arm roll (z),
  elbow (y), forearm roll (z), wrist pitch (y), flange roll (z). Zero configuration
  points straight up; reach from the shoulder (arm_joint2) to `tool` is 1.02 m.
  arm_joint7's axis is written un-normalised (0 0 2) on purpose: the loader
  must normalise it. Intended root: fixed.
  Hand-written for the mcop sandbox (not derived from any published robot file).
  Units SI, z up. Every shape appears as visual and as identical collision;
  each inertial is computed from the shapes' closed-form inertias (see comments).
-->
<robot name="arm7">
  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="grey"><color rgba="0.45 0.45 0.5 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>

  <!-- pedestal bolted to the floor -->
  <link name="arm_base">
    <!-- pedestal: cylinder r=0.08 h=0.1 m, 4 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.009733333333" ixy="0" ixz="0" iyy="0.009733333333" iyz="0" izz="0.0128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </collision>
  </link>

  <!-- shoulder pan -->
  <joint name="arm_joint1" type="revolute">
    <parent link="arm_base"/>
    <child link="arm_link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="150"/>
  </joint>

  <!-- turret -->
  <link name="arm_link1">
    <!-- turret: cylinder r=0.06 h=0.15 m, 3 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.008325" ixy="0" ixz="0" iyy="0.008325" iyz="0" izz="0.0054"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
  </link>

  <!-- shoulder lift (positive tips the arm toward +x) -->
  <joint name="arm_joint2" type="revolute">
    <parent link="arm_link1"/>
    <child link="arm_link2"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="150"/>
  </joint>

  <!-- shoulder -->
  <link name="arm_link2">
    <!-- composite inertia: shape inertias rotated into the link frame and
         moved to the common COM with the parallel-axis theorem -->
    <!-- shoulder housing along y: cylinder r=0.06 h=0.12 m, 0.9 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <!-- shoulder tube: cylinder r=0.05 h=0.15 m, 1.3 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.044318181818" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.008131477273" ixy="0" ixz="0" iyy="0.007861477273" iyz="0" izz="0.003515"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
    </collision>
  </link>

  <!-- upper-arm roll -->
  <joint name="arm_joint3" type="revolute">
    <parent link="arm_link2"/>
    <child link="arm_link1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2.5" effort="80"/>
  </joint>

  <!-- upper arm -->
  <link name="arm_link3">
    <!-- upper arm: cylinder r=0.05 h=0.25 m, 2.2 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.012833333333" ixy="0" ixz="0" iyy="0.012833333333" iyz="0" izz="0.00275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.25"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.25"/></geometry>
    </collision>
  </link>

  <!-- elbow -->
  <joint name="arm_joint4" type="revolute">
    <parent link="arm_link3"/>
    <child link="arm_link4"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" velocity="2.5" effort="80"/>
  </joint>

  <!-- elbow -->
  <link name="arm_link4">
    <!-- composite inertia: shape inertias rotated into the link frame and
         moved to the common COM with the parallel-axis theorem -->
    <!-- elbow housing along y: cylinder r=0.05 h=0.1 m, 0.6 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <!-- elbow tube: cylinder r=0.045 h=0.15 m, 0.9 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005043125" ixy="0" ixz="0" iyy="0.004918125" iyz="0" izz="0.00178625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796326795 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
    </collision>
  </link>

  <!-- forearm roll -->
  <joint name="arm_joint5" type="revolute">
    <parent link="arm_link4"/>
    <child link="arm_link5"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="3" effort="30"/>
  </joint>

  <!-- forearm -->
  <link name="arm_link5">
    <!-- forearm: cylinder r=0.04 h=0.25 m, 1.3 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.007290833333" ixy="0" ixz="0" iyy="0.007290833333" iyz="0" izz="0.00104"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </collision>
  </link>

  <!-- wrist pitch -->
  <joint name="arm_joint6" type="revolute">
    <parent link="arm_link5"/>
    <child link="arm_link6"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="3" effort="30"/>
  </joint>

  <!-- wrist -->
  <link name="arm_link6">
    <!-- wrist block: box 0.07 x 0.07 x 0.08 m, 0.6 kg: I = m/12 (b^2+c^2), ... -->
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000565" ixy="0" ixz="0" iyy="0.000565" iyz="0" izz="0.00049"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.08"/></geometry>
    </collision>
  </link>

  <!-- flange roll; axis deliberately NOT normalised (0 0 2 == +z) -->
  <joint name="arm_joint7" type="revolute">
    <parent link="arm_link6"/>
    <child link="arm_link7"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-3" upper="3" velocity="4" effort="10"/>
  </joint>

  <!-- flange -->
  <link name="arm_link7">
    <!-- flange: cylinder r=0.035 h=0.04 m, 0.3 kg: I_axis = m r^2/2, I_across = m (3r^2+h^2)/12 -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000131875" ixy="0" ixz="0" iyy="0.000131875" iyz="0" izz="0.00018375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="arm_link7"/>
    <child link="tool"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>

  <!-- tool centre point, 0.1 m beyond the flange face -->
  <link name="tool"/>
</robot>
