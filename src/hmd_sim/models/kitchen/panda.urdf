<?xml version="1.0"?>
<!-- The Franka Panda of hmd_ros's kitchen scene (src/hmd_sim/models/kitchen/kitchen.xml) for
     robot_state_publisher and rviz: the same links, joint origins, axes and limits, inertias and
     primitive shapes (each capsule drawn as a cylinder and two spheres; URDF has no capsule).
     Written once from the compiled MJCF; test_panda_urdf checks every joint against it. -->
<robot name="panda0">
  <link name="panda0_link0">
    <inertial>
      <origin xyz="-0.04 0 0.06" rpy="0 -0 0"/>
      <mass value="2.91242"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.04 0 -0.9" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.12" length="1.8"/></geometry>
      <material name="panda0_link0_1"><color rgba="0.4 0.4 0.42 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.025 0 0.085" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><cylinder radius="0.08" length="0.12083"/></geometry>
      <material name="panda0_link0_2"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.025 0 0.085" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><cylinder radius="0.08" length="0.12083"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.05 0 0.03" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="panda0_link0_2"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.05 0 0.03" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="1.04083e-17 0 0.14" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="panda0_link0_2"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="1.04083e-17 0 0.14" rpy="-3.14159 -0.426627 3.14159"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <link name="panda0_link1">
    <inertial>
      <origin xyz="0 -0.03 -0.12" rpy="0 -0 0"/>
      <mass value="2.7063"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
      <material name="panda0_link1_3"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -9.79717e-18 -0.19" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda0_link1_3"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -9.79717e-18 -0.19" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 9.79717e-18 -0.03" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda0_link1_3"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 9.79717e-18 -0.03" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <link name="panda0_link2">
    <inertial>
      <origin xyz="0 -0.07 0.03" rpy="0 -0 0"/>
      <mass value="2.73046"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.095 -0.015" rpy="-1.7274 0 0"/>
      <geometry><cylinder radius="0.065" length="0.192354"/></geometry>
      <material name="panda0_link2_4"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.095 -0.015" rpy="-1.7274 0 0"/>
      <geometry><cylinder radius="0.065" length="0.192354"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.03" rpy="-1.7274 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda0_link2_4"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="-1.7274 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.19 1.38778e-17" rpy="-1.7274 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda0_link2_4"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.19 1.38778e-17" rpy="-1.7274 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <link name="panda0_link3">
    <inertial>
      <origin xyz="0.04 0.02 -0.06" rpy="0 -0 0"/>
      <mass value="2.04104"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda0_link3_5"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -7.34788e-18 -0.14" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="panda0_link3_5"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -7.34788e-18 -0.14" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 7.34788e-18 -0.02" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="panda0_link3_5"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 7.34788e-18 -0.02" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.05125 0 -0.01" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><cylinder radius="0.055" length="0.065622"/></geometry>
      <material name="panda0_link3_6"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.05125 0 -0.01" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><cylinder radius="0.055" length="0.065622"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.02 0 -0.02" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda0_link3_6"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.02" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0825 0 -1.21431e-17" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda0_link3_6"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0825 0 -1.21431e-17" rpy="-3.14159 -1.26109 3.14159"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <link name="panda0_link4">
    <inertial>
      <origin xyz="-0.04 0.05 0.03" rpy="0 -0 0"/>
      <mass value="2.08129"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="-0.04125 0.045 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><cylinder radius="0.055" length="0.122091"/></geometry>
      <material name="panda0_link4_7"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.04125 0.045 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><cylinder radius="0.055" length="0.122091"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda0_link4_7"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0825 0.09 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda0_link4_7"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0825 0.09 0" rpy="1.5708 0.741947 0.741947"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <link name="panda0_link5">
    <inertial>
      <origin xyz="0 0.04 -0.11" rpy="0 -0 0"/>
      <mass value="3.00049"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.155" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.05" length="0.21"/></geometry>
      <material name="panda0_link5_8"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.155" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.05" length="0.21"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -1.28588e-17 -0.26" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda0_link5_8"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -1.28588e-17 -0.26" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 1.28588e-17 -0.05" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda0_link5_8"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 1.28588e-17 -0.05" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 -0.07" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.03" length="0.1"/></geometry>
      <material name="panda0_link5_9"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.08 -0.07" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.03" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 -0.02" rpy="0 -0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="panda0_link5_9"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.08 -0.02" rpy="0 -0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 -0.12" rpy="0 -0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="panda0_link5_9"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.08 -0.12" rpy="0 -0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="panda0_link6">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 -0 0"/>
      <mass value="1.3235"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <origin xyz="0.044 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.088"/></geometry>
      <material name="panda0_link6_10"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.044 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.088"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda0_link6_10"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.088 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda0_link6_10"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.088 0 -0.02" rpy="0 -1.5708 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="panda0_link7">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 -0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
      <material name="panda0_link7_11"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="3.14159 -0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -3.67394e-18 0" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="panda0_link7_11"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -3.67394e-18 0" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 3.67394e-18 0.06" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="panda0_link7_11"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 3.67394e-18 0.06" rpy="3.14159 -0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="panda0_hand">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 -0 0"/>
      <mass value="0.81909"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 -0 0"/>
      <geometry><box size="0.05 0.19 0.056"/></geometry>
      <material name="panda0_hand_12"><color rgba="0.92 0.92 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 -0 0"/>
      <geometry><box size="0.05 0.19 0.056"/></geometry>
    </collision>
  </link>
  <link name="panda0_leftfinger">
    <inertial>
      <origin xyz="0 0.01 0.025" rpy="0 -0 0"/>
      <mass value="0.0927059"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.026" rpy="0 -0 0"/>
      <geometry><box size="0.02 0.02 0.052"/></geometry>
      <material name="panda0_leftfinger_13"><color rgba="0.3 0.3 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.01 0.026" rpy="0 -0 0"/>
      <geometry><box size="0.02 0.02 0.052"/></geometry>
    </collision>
  </link>
  <link name="panda0_rightfinger">
    <inertial>
      <origin xyz="0 -0.01 0.025" rpy="0 -0 0"/>
      <mass value="0.0927059"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0.026" rpy="0 -0 0"/>
      <geometry><box size="0.02 0.02 0.052"/></geometry>
      <material name="panda0_rightfinger_14"><color rgba="0.3 0.3 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.01 0.026" rpy="0 -0 0"/>
      <geometry><box size="0.02 0.02 0.052"/></geometry>
    </collision>
  </link>
  <joint name="panda0_joint1" type="revolute">
    <parent link="panda0_link0"/>
    <child link="panda0_link1"/>
    <origin xyz="0 0 0.333" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
  <joint name="panda0_joint2" type="revolute">
    <parent link="panda0_link1"/>
    <child link="panda0_link2"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
  <joint name="panda0_joint3" type="revolute">
    <parent link="panda0_link2"/>
    <child link="panda0_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5708 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
  <joint name="panda0_joint4" type="revolute">
    <parent link="panda0_link3"/>
    <child link="panda0_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5708 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.4" effort="87" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
  <joint name="panda0_joint5" type="revolute">
    <parent link="panda0_link4"/>
    <child link="panda0_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2"/>
    <dynamics damping="10"/>
  </joint>
  <joint name="panda0_joint6" type="revolute">
    <parent link="panda0_link5"/>
    <child link="panda0_link6"/>
    <origin xyz="0 0 0" rpy="0.785398 -1.56967 0.785398"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6573" upper="2.1127" effort="12" velocity="2"/>
    <dynamics damping="10"/>
  </joint>
  <joint name="panda0_joint7" type="revolute">
    <parent link="panda0_link6"/>
    <child link="panda0_link7"/>
    <origin xyz="0.088 0 0" rpy="1.56967 -0.7854 0.000796329"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2"/>
    <dynamics damping="10"/>
  </joint>
  <joint name="panda0_hand_joint" type="fixed">
    <parent link="panda0_link7"/>
    <child link="panda0_hand"/>
    <origin xyz="0 0 0.107" rpy="3.14159 3.14159 2.3562"/>
  </joint>
  <joint name="panda0_finger_joint1" type="prismatic">
    <parent link="panda0_hand"/>
    <child link="panda0_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
  <joint name="panda0_finger_joint2" type="prismatic">
    <parent link="panda0_hand"/>
    <child link="panda0_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 -0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="2"/>
    <dynamics damping="100"/>
  </joint>
</robot>
