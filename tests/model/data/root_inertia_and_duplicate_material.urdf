<?xml version="1.0"?>
<!-- The committed URDF before issue 13: an inertia on the root link and carriage_mat defined twice with two colours (urdf_kdl_check must flag both). -->
<!-- Mitsubishi RV-M1 on a linear slide. Frames: standard D-H of the paper's Table 1 as
     interpreted in models/README.md. Masses are estimates (arm 19.0 kg); inertias are
     those of the solid primitives below (uniform density, parallel-axis theorem). -->
<robot name="rvm1_slide">
  <link name="base_link">
    <inertial>
      <origin xyz="0.3 0 -0.025" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.035125" ixy="0" ixz="0" iyy="2.453125" iyz="0" izz="2.482"/>
    </inertial>
    <visual>
      <origin xyz="0.3 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="1.4 0.16 0.05"/></geometry>
      <material name="base_link_mat"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.3 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="1.4 0.16 0.05"/></geometry>
    </collision>
  </link>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0.0680566038" rpy="0 0 0"/>
      <mass value="10.6"/>
      <inertia ixx="0.0470354327" ixy="0" ixz="0" iyy="0.0605554327" iyz="0" izz="0.0659466667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.24 0.2 0.03"/></geometry>
      <material name="carriage_mat"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.24 0.2 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <geometry><box size="0.2 0.16 0.118"/></geometry>
      <material name="carriage_mat"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <geometry><box size="0.2 0.16 0.118"/></geometry>
    </collision>
  </link>
  <link name="waist_link">
    <inertial>
      <origin xyz="0 0 0.076" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0119263333" ixy="0" ixz="0" iyy="0.0119263333" iyz="0" izz="0.00845"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.152"/></geometry>
      <material name="waist_link_mat"><color rgba="0.95 0.55 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.152"/></geometry>
    </collision>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.00422916667" ixy="0" ixz="0" iyy="0.0303916667" iyz="0" izz="0.0298958333"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.31 0.08 0.09"/></geometry>
      <material name="upper_arm_mat"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.31 0.08 0.09"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.00204166667" ixy="0" ixz="0" iyy="0.00635416667" iyz="0" izz="0.00635416667"/>
    </inertial>
    <visual>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.07 0.07"/></geometry>
      <material name="forearm_mat"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.07 0.07"/></geometry>
    </collision>
  </link>
  <link name="wrist_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="wrist_link_mat"><color rgba="0.95 0.55 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
  <link name="roll_link">
    <inertial>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001971" ixy="0" ixz="0" iyy="0.0001971" iyz="0" izz="0.000135"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.072"/></geometry>
      <material name="roll_link_mat"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.072"/></geometry>
    </collision>
  </link>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000651041667" ixy="0" ixz="0" iyy="0.000804166667" iyz="0" izz="0.000255208333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.035 0.12"/></geometry>
      <material name="hand_mat"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.035 0.12"/></geometry>
    </collision>
  </link>
  <link name="tool_point">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="tool_point_mat"><color rgba="0.9 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base_link"/>
    <child link="carriage"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="0.40000000000000002" effort="133"/>
  </joint>
  <joint name="waist" type="revolute">
    <parent link="carriage"/>
    <child link="waist_link"/>
    <origin xyz="0 0 0.148" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" velocity="2.0943951023931953" effort="45"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="waist_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.152" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.52359877559829882" upper="1.7453292519943295" velocity="1.2566370614359172" effort="76"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.25 0 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="0.17453292519943295" velocity="1.9024088846738192" effort="50"/>
  </joint>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_link"/>
    <origin xyz="-0.16 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="1.7453292519943295" effort="41"/>
  </joint>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_link"/>
    <child link="roll_link"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" velocity="2.8448866807507573" effort="25"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="roll_link"/>
    <child link="hand"/>
    <origin xyz="0 0 0.072" rpy="0 0 0"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="hand"/>
    <child link="tool_point"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
</robot>
