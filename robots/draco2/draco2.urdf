<?xml version="1.0"?>
<!-- pushbench Draco2: 10-DoF line-foot biped (Draco, D-19 lineage).
     Kinematics and masses from D-19 = junhyeokahn/PnC RobotModel/Robot/Draco/DracoFixed.urdf @ 1f838317; limits, inertia replacements,
     contact points and primitive collision shapes as documented in docs/robots.md. -->
<robot name="draco2">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <!-- floating base; frame at the hip-yaw plane -->
  <link name="Torso">
    <inertial>
      <origin xyz="-0.01339 0.0007535 0.1078" rpy="0 0 0"/>
      <mass value="9.67"/>
      <inertia ixx="0.05852" ixy="-9.467e-05" ixz="-0.006144" iyy="0.06516" iyz="-0.0002306" izz="0.01784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.15 0.25 0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.15 0.25 0.3"/></geometry>
    </collision>
  </link>
  <joint name="lHipYaw" type="revolute">
    <parent link="Torso"/>
    <child link="lHipYaw"/>
    <origin xyz="-0.0222 0.087 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.101 x 0.204 x 0.247 m (mesh AABB), D-19 placeholder replaced -->
  <link name="lHipYaw">
    <inertial>
      <origin xyz="0 0.07 0.05" rpy="0 0 0"/>
      <mass value="2.962"/>
      <inertia ixx="0.0253312708" ixy="0" ixz="0" iyy="0.0175770017" iyz="0" izz="0.0127901628"/>
    </inertial>
    <visual>
      <origin xyz="0 0.07 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.07 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="lHipRoll" type="revolute">
    <parent link="lHipYaw"/>
    <child link="lHipRoll"/>
    <origin xyz="0 0.07 -0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.053 x 0.108 x 0.109 m (mesh AABB), D-19 placeholder replaced -->
  <link name="lHipRoll">
    <inertial>
      <origin xyz="0 0.022 -0.02" rpy="0 0 0"/>
      <mass value="0.408"/>
      <inertia ixx="0.00080053" ixy="0" ixz="0" iyy="0.00049946" iyz="0" izz="0.000492082"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.01 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="lHipPitch" type="revolute">
    <parent link="lHipRoll"/>
    <child link="lHipPitch"/>
    <origin xyz="0 0.01 -0.065" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.04" upper="0.5" effort="200" velocity="10"/>
  </joint>
  <link name="lHipPitch">
    <inertial>
      <origin xyz="0.0009 0.0066 -0.24" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0555" ixy="0.0001" ixz="0.0039" iyy="0.0595" iyz="0.0001" izz="0.0059"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.36"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.36"/></geometry>
    </collision>
  </link>
  <joint name="lKnee" type="revolute">
    <parent link="lHipPitch"/>
    <child link="lKnee"/>
    <origin xyz="0 -0.0168 -0.48" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: D-19 measured, izz 0.0016 -> 0.0017 (triangle inequality) -->
  <link name="lKnee">
    <inertial>
      <origin xyz="0.0161 0.0167 -0.275" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0224" ixy="0.0001" ixz="-0.0005" iyy="0.024" iyz="0.0001" izz="0.0017"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0.0168 -0.24" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.32"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0.0168 -0.24" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.32"/></geometry>
    </collision>
  </link>
  <!-- rpy (0, -1.57, 0) as in D-19: the foot is flat when HipPitch + Knee + Ankle = 1.57 -->
  <joint name="lAnkle" type="revolute">
    <parent link="lKnee"/>
    <child link="lAnkle"/>
    <origin xyz="0.0011 0.0168 -0.48" rpy="0 -1.57 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.901" upper="2.33" effort="100" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.185 x 0.05 x 0.103 m (mesh AABB), D-19 placeholder replaced -->
  <link name="lAnkle">
    <inertial>
      <origin xyz="0.0108 0 -0.0443" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000436966667" ixy="0" ixz="0" iyy="0.00149446667" iyz="0" izz="0.00122416667"/>
    </inertial>
    <visual>
      <origin xyz="0.08 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.05 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.08 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.05 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- contact frames: massless (no inertial) -->
  <joint name="lFootFront" type="fixed">
    <parent link="lAnkle"/>
    <child link="lFootFront"/>
    <origin xyz="0.08 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="lFootFront"/>
  <joint name="lFootBack" type="fixed">
    <parent link="lAnkle"/>
    <child link="lFootBack"/>
    <origin xyz="-0.05 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="lFootBack"/>
  <joint name="lFootCenter" type="fixed">
    <parent link="lAnkle"/>
    <child link="lFootCenter"/>
    <origin xyz="0.015 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="lFootCenter"/>
  <joint name="rHipYaw" type="revolute">
    <parent link="Torso"/>
    <child link="rHipYaw"/>
    <origin xyz="-0.0222 -0.087 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.101 x 0.204 x 0.247 m (mesh AABB), D-19 placeholder replaced -->
  <link name="rHipYaw">
    <inertial>
      <origin xyz="0 -0.07 0.05" rpy="0 0 0"/>
      <mass value="2.962"/>
      <inertia ixx="0.0253312708" ixy="0" ixz="0" iyy="0.0175770017" iyz="0" izz="0.0127901628"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.07 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.07 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="rHipRoll" type="revolute">
    <parent link="rHipYaw"/>
    <child link="rHipRoll"/>
    <origin xyz="0 -0.07 -0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.053 x 0.108 x 0.109 m (mesh AABB), D-19 placeholder replaced -->
  <link name="rHipRoll">
    <inertial>
      <origin xyz="0 -0.022 -0.02" rpy="0 0 0"/>
      <mass value="0.408"/>
      <inertia ixx="0.00080053" ixy="0" ixz="0" iyy="0.00049946" iyz="0" izz="0.000492082"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.01 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="rHipPitch" type="revolute">
    <parent link="rHipRoll"/>
    <child link="rHipPitch"/>
    <origin xyz="0 -0.01 -0.065" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.04" upper="0.5" effort="200" velocity="10"/>
  </joint>
  <link name="rHipPitch">
    <inertial>
      <origin xyz="0.0009 0.0066 -0.24" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0555" ixy="0.0001" ixz="0.0039" iyy="0.0595" iyz="0.0001" izz="0.0059"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.36"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.36"/></geometry>
    </collision>
  </link>
  <joint name="rKnee" type="revolute">
    <parent link="rHipPitch"/>
    <child link="rKnee"/>
    <origin xyz="0 0.01675 -0.48" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9" effort="200" velocity="10"/>
  </joint>
  <!-- inertia: D-19 measured, izz 0.0016 -> 0.0017 (triangle inequality) -->
  <link name="rKnee">
    <inertial>
      <origin xyz="-0.0161 -0.0168 -0.275" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0224" ixy="0.0001" ixz="-0.0005" iyy="0.024" iyz="0.0001" izz="0.0017"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 -0.0168 -0.24" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.32"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 -0.0168 -0.24" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.32"/></geometry>
    </collision>
  </link>
  <!-- rpy (0, -1.57, 0) as in D-19: the foot is flat when HipPitch + Knee + Ankle = 1.57 -->
  <joint name="rAnkle" type="revolute">
    <parent link="rKnee"/>
    <child link="rAnkle"/>
    <origin xyz="0.0011 -0.0168 -0.48" rpy="0 -1.57 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.901" upper="2.33" effort="100" velocity="10"/>
  </joint>
  <!-- inertia: solid box 0.185 x 0.05 x 0.103 m (mesh AABB), D-19 placeholder replaced -->
  <link name="rAnkle">
    <inertial>
      <origin xyz="0.0108 0 -0.0443" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000436966667" ixy="0" ixz="0" iyy="0.00149446667" iyz="0" izz="0.00122416667"/>
    </inertial>
    <visual>
      <origin xyz="0.08 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.05 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.08 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.05 0 -0.034" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- contact frames: massless (no inertial) -->
  <joint name="rFootFront" type="fixed">
    <parent link="rAnkle"/>
    <child link="rFootFront"/>
    <origin xyz="0.08 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="rFootFront"/>
  <joint name="rFootBack" type="fixed">
    <parent link="rAnkle"/>
    <child link="rFootBack"/>
    <origin xyz="-0.05 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="rFootBack"/>
  <joint name="rFootCenter" type="fixed">
    <parent link="rAnkle"/>
    <child link="rFootCenter"/>
    <origin xyz="0.015 0 -0.044" rpy="0 0 0"/>
  </joint>
  <link name="rFootCenter"/>
</robot>
