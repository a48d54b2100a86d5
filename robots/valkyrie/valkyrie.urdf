<?xml version="1.0"?>
<!-- pushbench Valkyrie: NASA Valkyrie R5 with the 28 actuated joints of the paper's model
     (legs 6+6, torso 3, neck 3, arms 5+5). Kinematics, limits and inertials from V-PnC =
     junhyeokahn/PnC RobotSystem/RobotModel/Robot/Valkyrie/valkyrie.urdf @ c2254af1 (NASA val_description);
     wrists, fingers and lidar fixed and merged, primitive collision shapes: see docs/robots.md. -->
<robot name="valkyrie">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <!-- floating base -->
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.00532 -0.003512 -0.0036" rpy="0 0 0"/>
      <mass value="8.22"/>
      <inertia ixx="0.1187" ixy="-0.0001435" ixz="0.003271" iyy="0.09796" iyz="0.00216" izz="0.08385"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.22 0.32 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.22 0.32 0.12"/></geometry>
    </collision>
  </link>
  <joint name="leftHipYaw" type="revolute">
    <parent link="pelvis"/>
    <child link="leftHipYawLink"/>
    <origin xyz="0 0.1016 -0.1853" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.4141" upper="1.1" effort="190" velocity="5.89"/>
  </joint>
  <link name="leftHipYawLink">
    <inertial>
      <origin xyz="0.02176 -0.00131 0.03867" rpy="0 0 0"/>
      <mass value="2.39"/>
      <inertia ixx="0.01726" ixy="0" ixz="0" iyy="0.01487" iyz="0" izz="0.01124"/>
    </inertial>
  </link>
  <joint name="leftHipRoll" type="revolute">
    <parent link="leftHipYawLink"/>
    <child link="leftHipRollLink"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.467" upper="0.5515" effort="350" velocity="7"/>
  </joint>
  <link name="leftHipRollLink">
    <inertial>
      <origin xyz="0.01296 0.00755 -0.01595" rpy="0 0 0"/>
      <mass value="3.665"/>
      <inertia ixx="0.005979" ixy="-0.0002348" ixz="0.000554" iyy="0.009373" iyz="0.000779" izz="0.008193"/>
    </inertial>
  </link>
  <joint name="leftHipPitch" type="revolute">
    <parent link="leftHipRollLink"/>
    <child link="leftHipPitchLink"/>
    <origin xyz="0 0 -0.0609" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.42" upper="1.619" effort="350" velocity="6.11"/>
  </joint>
  <link name="leftHipPitchLink">
    <inertial>
      <origin xyz="0.01669 0.0914 -0.2079" rpy="0 0 0"/>
      <mass value="10.2"/>
      <inertia ixx="0.2408" ixy="3.591e-05" ixz="0.003699" iyy="0.2569" iyz="-0.001333" izz="0.02328"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.075 -0.21" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.02 0.075 -0.21" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.3"/></geometry>
    </collision>
  </link>
  <joint name="leftKneePitch" type="revolute">
    <parent link="leftHipPitchLink"/>
    <child link="leftKneePitchLink"/>
    <origin xyz="0.00011223 0.036105 -0.43096" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.083" upper="2.057" effort="350" velocity="6.11"/>
  </joint>
  <link name="leftKneePitchLink">
    <inertial>
      <origin xyz="-0.02218 0.001703 -0.1894" rpy="0 0 0"/>
      <mass value="6.2"/>
      <inertia ixx="0.08694" ixy="9.929e-05" ixz="0.0005732" iyy="0.09158" iyz="0.0003137" izz="0.01402"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.24"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.24"/></geometry>
    </collision>
  </link>
  <joint name="leftAnklePitch" type="revolute">
    <parent link="leftKneePitchLink"/>
    <child link="leftAnklePitchLink"/>
    <origin xyz="-0.010238 0 -0.40627" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8644" upper="0.875" effort="205" velocity="11"/>
  </joint>
  <link name="leftAnklePitchLink">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.377e-06" ixy="0" ixz="0" iyy="4.322e-06" iyz="0" izz="7.015e-06"/>
    </inertial>
  </link>
  <joint name="leftAnkleRoll" type="revolute">
    <parent link="leftAnklePitchLink"/>
    <child link="leftFoot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349" upper="0.348" effort="205" velocity="11"/>
  </joint>
  <!-- sole box: V-NASA centre (0.045, 0, -0.056), see docs/robots.md -->
  <link name="leftFoot">
    <inertial>
      <origin xyz="0.0377 0.005161 -0.04763" rpy="0 0 0"/>
      <mass value="2.27"/>
      <inertia ixx="0.006239" ixy="0.0002172" ixz="0.001341" iyy="0.01779" iyz="-0.0001877" izz="0.02077"/>
    </inertial>
    <visual>
      <origin xyz="0.045 0 -0.056" rpy="0 0 0"/>
      <geometry><box size="0.27 0.16 0.064"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.045 0 -0.056" rpy="0 0 0"/>
      <geometry><box size="0.27 0.16 0.064"/></geometry>
    </collision>
  </link>
  <joint name="leftCOP_Offset" type="fixed">
    <parent link="leftFoot"/>
    <child link="leftCOP_Frame"/>
    <origin xyz="0.0189 0 -0.0783" rpy="0 0 0"/>
  </joint>
  <link name="leftCOP_Frame">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.333e-05" ixy="0" ixz="0" iyy="8.333e-05" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="rightHipYaw" type="revolute">
    <parent link="pelvis"/>
    <child link="rightHipYawLink"/>
    <origin xyz="0 -0.1016 -0.1853" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1" upper="0.4141" effort="190" velocity="5.89"/>
  </joint>
  <link name="rightHipYawLink">
    <inertial>
      <origin xyz="0.02176 0.00131 0.03867" rpy="0 0 0"/>
      <mass value="2.39"/>
      <inertia ixx="0.01726" ixy="0" ixz="0" iyy="0.01487" iyz="0" izz="0.01124"/>
    </inertial>
  </link>
  <joint name="rightHipRoll" type="revolute">
    <parent link="rightHipYawLink"/>
    <child link="rightHipRollLink"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5515" upper="0.467" effort="350" velocity="7"/>
  </joint>
  <link name="rightHipRollLink">
    <inertial>
      <origin xyz="0.01296 -0.00755 -0.01595" rpy="0 0 0"/>
      <mass value="3.665"/>
      <inertia ixx="0.005979" ixy="0.0002348" ixz="0.000554" iyy="0.009373" iyz="-0.000779" izz="0.008193"/>
    </inertial>
  </link>
  <joint name="rightHipPitch" type="revolute">
    <parent link="rightHipRollLink"/>
    <child link="rightHipPitchLink"/>
    <origin xyz="0 0 -0.0609" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.42" upper="1.619" effort="350" velocity="6.11"/>
  </joint>
  <link name="rightHipPitchLink">
    <inertial>
      <origin xyz="0.01669 -0.0914 -0.2079" rpy="0 0 0"/>
      <mass value="10.2"/>
      <inertia ixx="0.2408" ixy="-3.591e-05" ixz="0.003699" iyy="0.2569" iyz="0.001333" izz="0.02328"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.075 -0.21" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.02 -0.075 -0.21" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.3"/></geometry>
    </collision>
  </link>
  <joint name="rightKneePitch" type="revolute">
    <parent link="rightHipPitchLink"/>
    <child link="rightKneePitchLink"/>
    <origin xyz="0.00011223 -0.036105 -0.43096" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.083" upper="2.057" effort="350" velocity="6.11"/>
  </joint>
  <link name="rightKneePitchLink">
    <inertial>
      <origin xyz="-0.02218 0.001703 -0.1894" rpy="0 0 0"/>
      <mass value="6.2"/>
      <inertia ixx="0.08694" ixy="9.929e-05" ixz="0.0005732" iyy="0.09158" iyz="0.0003137" izz="0.01402"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.24"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.24"/></geometry>
    </collision>
  </link>
  <joint name="rightAnklePitch" type="revolute">
    <parent link="rightKneePitchLink"/>
    <child link="rightAnklePitchLink"/>
    <origin xyz="-0.010238 0 -0.40627" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8644" upper="0.875" effort="205" velocity="11"/>
  </joint>
  <link name="rightAnklePitchLink">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.377e-06" ixy="0" ixz="0" iyy="4.322e-06" iyz="0" izz="7.015e-06"/>
    </inertial>
  </link>
  <joint name="rightAnkleRoll" type="revolute">
    <parent link="rightAnklePitchLink"/>
    <child link="rightFoot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349" upper="0.348" effort="205" velocity="11"/>
  </joint>
  <!-- sole box: V-NASA centre (0.045, 0, -0.056), see docs/robots.md -->
  <link name="rightFoot">
    <inertial>
      <origin xyz="0.0377 0.005161 -0.04763" rpy="0 0 0"/>
      <mass value="2.27"/>
      <inertia ixx="0.006239" ixy="0.0002172" ixz="0.001341" iyy="0.01779" iyz="-0.0001877" izz="0.02077"/>
    </inertial>
    <visual>
      <origin xyz="0.045 0 -0.056" rpy="0 0 0"/>
      <geometry><box size="0.27 0.16 0.064"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.045 0 -0.056" rpy="0 0 0"/>
      <geometry><box size="0.27 0.16 0.064"/></geometry>
    </collision>
  </link>
  <joint name="rightCOP_Offset" type="fixed">
    <parent link="rightFoot"/>
    <child link="rightCOP_Frame"/>
    <origin xyz="0.0189 0 -0.0783" rpy="0 0 0"/>
  </joint>
  <link name="rightCOP_Frame">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.333e-05" ixy="0" ixz="0" iyy="8.333e-05" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="torsoYaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torsoYawLink"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.329" upper="1.181" effort="190" velocity="5.89"/>
  </joint>
  <link name="torsoYawLink">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0006084" ixy="-1.172e-06" ixz="1.647e-06" iyy="0.0006203" iyz="-2.33e-07" izz="0.001078"/>
    </inertial>
  </link>
  <joint name="torsoPitch" type="revolute">
    <parent link="torsoYawLink"/>
    <child link="torsoPitchLink"/>
    <origin xyz="0.04191 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.13" upper="0.666" effort="150" velocity="9"/>
  </joint>
  <link name="torsoPitchLink">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.032e-05" ixy="0" ixz="-1.145e-06" iyy="2.127e-05" iyz="0" izz="2.829e-05"/>
    </inertial>
  </link>
  <joint name="torsoRoll" type="revolute">
    <parent link="torsoPitchLink"/>
    <child link="torso"/>
    <origin xyz="0 0 0.0203" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.23" upper="0.255" effort="150" velocity="9"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="-0.09555 -0.003337 0.2431" rpy="0 0 0"/>
      <mass value="39.47"/>
      <inertia ixx="0.8733" ixy="9.956e-05" ixz="0.06135" iyy="1.011" iyz="0.001818" izz="0.7784"/>
    </inertial>
    <visual>
      <origin xyz="-0.08 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.36 0.3 0.32"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.08 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.36 0.3 0.32"/></geometry>
    </collision>
  </link>
  <joint name="lowerNeckPitch" type="revolute">
    <parent link="torso"/>
    <child link="lowerNeckPitchLink"/>
    <origin xyz="0.020352 0 0.33845" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.162" effort="26" velocity="5"/>
  </joint>
  <link name="lowerNeckPitchLink">
    <inertial>
      <origin xyz="-0.02 0 0.04" rpy="0 0 0"/>
      <mass value="1.05"/>
      <inertia ixx="0.001471" ixy="-0.000126" ixz="0.0006325" iyy="0.001852" iyz="0.000243" izz="0.0008321"/>
    </inertial>
  </link>
  <joint name="neckYaw" type="revolute">
    <parent link="lowerNeckPitchLink"/>
    <child link="neckYawLink"/>
    <origin xyz="-0.051924 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.04719755" upper="1.04719755" effort="26" velocity="5"/>
  </joint>
  <link name="neckYawLink">
    <inertial>
      <origin xyz="-0.03 -0.01 0.15" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.001998" ixy="-0.0001801" ixz="0.0007237" iyy="0.00292" iyz="0.0002465" izz="0.00212"/>
    </inertial>
  </link>
  <joint name="upperNeckPitch" type="revolute">
    <parent link="neckYawLink"/>
    <child link="upperNeckPitchLink"/>
    <origin xyz="-0.06 0 0.196" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872" upper="0" effort="26" velocity="5"/>
  </joint>
  <link name="upperNeckPitchLink">
    <inertial>
      <origin xyz="0.1009 0.005783 0.03479" rpy="0 0 0"/>
      <mass value="3.89"/>
      <inertia ixx="0.03985" ixy="-0.0004704" ixz="-0.00283" iyy="0.04142" iyz="-0.0007826" izz="0.03684"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.24 0.22 0.24"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.24 0.22 0.24"/></geometry>
    </collision>
  </link>
  <joint name="multisense_head_root_joint" type="fixed">
    <parent link="upperNeckPitchLink"/>
    <child link="head"/>
    <origin xyz="0.18359 0 0.075354" rpy="-3.1416 0.1309 0"/>
  </joint>
  <!-- hokuyo lidar (0.0577 kg) merged in at the head CoM -->
  <link name="head">
    <inertial>
      <origin xyz="-0.07549 3.338e-05 0.02774" rpy="0 0 0"/>
      <mass value="1.4775"/>
      <inertia ixx="0.003969" ixy="-1.58e-06" ixz="-0.0008929" iyy="0.004118" iyz="-6.842e-07" izz="0.003524"/>
    </inertial>
  </link>
  <joint name="head_imu_joint" type="fixed">
    <parent link="head"/>
    <child link="head_imu_link"/>
    <origin xyz="-0.0475 0.035 0" rpy="0 0 0"/>
  </joint>
  <link name="head_imu_link"/>
  <joint name="leftShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="leftShoulderPitchLink"/>
    <origin xyz="-0.0316 0 0.2984" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.85" upper="2" effort="190" velocity="5.89"/>
  </joint>
  <link name="leftShoulderPitchLink">
    <inertial>
      <origin xyz="-0.012 0.251 0" rpy="0 0 0"/>
      <mass value="2.65"/>
      <inertia ixx="0.01372" ixy="0" ixz="0" iyy="0.0105" iyz="0" izz="0.01481"/>
    </inertial>
  </link>
  <joint name="leftShoulderRoll" type="revolute">
    <parent link="leftShoulderPitchLink"/>
    <child link="leftShoulderRollLink"/>
    <origin xyz="0 0.2499 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.519" upper="1.266" effort="190" velocity="5.89"/>
  </joint>
  <link name="leftShoulderRollLink">
    <inertial>
      <origin xyz="-0.008513 0.02068 -0.001088" rpy="0 0 0"/>
      <mass value="3.97"/>
      <inertia ixx="0.0146" ixy="-0.0006676" ixz="-3.629e-05" iyy="0.006452" iyz="-8.283e-05" izz="0.01685"/>
    </inertial>
  </link>
  <joint name="leftShoulderYaw" type="revolute">
    <parent link="leftShoulderRollLink"/>
    <child link="leftShoulderYawLink"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="2.18" effort="65" velocity="11.5"/>
  </joint>
  <link name="leftShoulderYawLink">
    <inertial>
      <origin xyz="-0.004304 0.2098 0.007295" rpy="0 0 0"/>
      <mass value="3.085"/>
      <inertia ixx="0.03936" ixy="-0.007827" ixz="-0.0007539" iyy="0.004906" iyz="0.002724" izz="0.04188"/>
    </inertial>
    <visual>
      <origin xyz="0 0.2 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.2 0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.2 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.2 0.11"/></geometry>
    </collision>
  </link>
  <joint name="leftElbowPitch" type="revolute">
    <parent link="leftShoulderYawLink"/>
    <child link="leftElbowPitchLink"/>
    <origin xyz="0.0254 0.33 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.174" upper="0.12" effort="65" velocity="11.5"/>
  </joint>
  <link name="leftElbowPitchLink">
    <inertial>
      <origin xyz="-0.02034 0.01472 0.0223" rpy="0 0 0"/>
      <mass value="1.83"/>
      <inertia ixx="0.003315" ixy="0.0005351" ixz="0.0007281" iyy="0.003506" iyz="-0.0004239" izz="0.003011"/>
    </inertial>
  </link>
  <joint name="leftForearmYaw" type="revolute">
    <parent link="leftElbowPitchLink"/>
    <child link="leftForearmLink"/>
    <origin xyz="-0.0254 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.019" upper="3.14" effort="26" velocity="5"/>
  </joint>
  <link name="leftForearmLink">
    <inertial>
      <origin xyz="0.015 0.13 0.01956" rpy="0 0 0"/>
      <mass value="2.476"/>
      <inertia ixx="0.01176" ixy="0.001301" ixz="-0.0007271" iyy="0.005072" iyz="0.001695" izz="0.01137"/>
    </inertial>
    <visual>
      <origin xyz="0 0.155 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.18 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.155 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.18 0.1"/></geometry>
    </collision>
  </link>
  <!-- wrist roll, not actuated in the paper's 28-DoF model: fixed -->
  <joint name="leftWristRoll" type="fixed">
    <parent link="leftForearmLink"/>
    <child link="leftWristRollLink"/>
    <origin xyz="0 0.2871 0" rpy="0 0 0"/>
  </joint>
  <link name="leftWristRollLink">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="3.025e-05" ixy="1.25e-07" ixz="3.6e-08" iyy="3.772e-05" iyz="0" izz="9.395e-06"/>
    </inertial>
  </link>
  <!-- wrist pitch: fixed -->
  <joint name="leftWristPitch" type="fixed">
    <parent link="leftWristRollLink"/>
    <child link="leftPalm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- palm with the 13 finger links (0.178 kg) merged in, fingers straight -->
  <link name="leftPalm">
    <inertial>
      <origin xyz="0.00296935385 0.0639043041 0.0031522314" rpy="0 0 0"/>
      <mass value="0.89"/>
      <inertia ixx="0.00236160478" ixy="4.30383681e-05" ixz="2.94599872e-05" iyy="0.00124962715" iyz="0.000111586967" izz="0.00149023214"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0.06 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0.06 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 0.09"/></geometry>
    </collision>
  </link>
  <joint name="rightShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="rightShoulderPitchLink"/>
    <origin xyz="-0.0316 0 0.2984" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.85" upper="2" effort="190" velocity="5.89"/>
  </joint>
  <link name="rightShoulderPitchLink">
    <inertial>
      <origin xyz="0.012 -0.251 0" rpy="0 0 0"/>
      <mass value="2.65"/>
      <inertia ixx="0.01372" ixy="0" ixz="0" iyy="0.0105" iyz="0" izz="0.01481"/>
    </inertial>
  </link>
  <joint name="rightShoulderRoll" type="revolute">
    <parent link="rightShoulderPitchLink"/>
    <child link="rightShoulderRollLink"/>
    <origin xyz="0 -0.2499 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.266" upper="1.519" effort="190" velocity="5.89"/>
  </joint>
  <link name="rightShoulderRollLink">
    <inertial>
      <origin xyz="0.008513 -0.02068 -0.001088" rpy="0 0 0"/>
      <mass value="3.97"/>
      <inertia ixx="0.0146" ixy="-0.0006676" ixz="3.629e-05" iyy="0.006452" iyz="8.283e-05" izz="0.01685"/>
    </inertial>
  </link>
  <joint name="rightShoulderYaw" type="revolute">
    <parent link="rightShoulderRollLink"/>
    <child link="rightShoulderYawLink"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="2.18" effort="65" velocity="11.5"/>
  </joint>
  <link name="rightShoulderYawLink">
    <inertial>
      <origin xyz="-0.004304 -0.2098 -0.007295" rpy="0 0 0"/>
      <mass value="3.085"/>
      <inertia ixx="0.03936" ixy="0.007827" ixz="0.0007539" iyy="0.004906" iyz="-0.002724" izz="0.04188"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.2 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.2 0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.2 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.2 0.11"/></geometry>
    </collision>
  </link>
  <joint name="rightElbowPitch" type="revolute">
    <parent link="rightShoulderYawLink"/>
    <child link="rightElbowPitchLink"/>
    <origin xyz="0.0254 -0.33 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.12" upper="2.174" effort="65" velocity="11.5"/>
  </joint>
  <link name="rightElbowPitchLink">
    <inertial>
      <origin xyz="-0.02034 -0.01472 -0.0223" rpy="0 0 0"/>
      <mass value="1.83"/>
      <inertia ixx="0.003315" ixy="-0.0005351" ixz="-0.0007281" iyy="0.003506" iyz="-0.0004239" izz="0.003011"/>
    </inertial>
  </link>
  <joint name="rightForearmYaw" type="revolute">
    <parent link="rightElbowPitchLink"/>
    <child link="rightForearmLink"/>
    <origin xyz="-0.0254 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.019" upper="3.14" effort="26" velocity="5"/>
  </joint>
  <link name="rightForearmLink">
    <inertial>
      <origin xyz="0.015 -0.13 0.01956" rpy="0 0 0"/>
      <mass value="2.476"/>
      <inertia ixx="0.01176" ixy="-0.001301" ixz="-0.0007271" iyy="0.005072" iyz="-0.001695" izz="0.01137"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.155 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.18 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.155 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.18 0.1"/></geometry>
    </collision>
  </link>
  <!-- wrist roll, not actuated in the paper's 28-DoF model: fixed -->
  <joint name="rightWristRoll" type="fixed">
    <parent link="rightForearmLink"/>
    <child link="rightWristRollLink"/>
    <origin xyz="0 -0.2871 0" rpy="0 0 0"/>
  </joint>
  <link name="rightWristRollLink">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="3.025e-05" ixy="-1.25e-07" ixz="-3.6e-08" iyy="3.772e-05" iyz="0" izz="9.395e-06"/>
    </inertial>
  </link>
  <!-- wrist pitch: fixed -->
  <joint name="rightWristPitch" type="fixed">
    <parent link="rightWristRollLink"/>
    <child link="rightPalm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- palm with the 13 finger links (0.178 kg) merged in, fingers straight -->
  <link name="rightPalm">
    <inertial>
      <origin xyz="0.00296935385 -0.0639043041 0.0031522314" rpy="0 0 0"/>
      <mass value="0.89"/>
      <inertia ixx="0.00236160478" ixy="2.57416319e-05" ixz="-4.82000128e-05" iyy="0.00124962715" iyz="-0.000111586967" izz="0.00149023214"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 -0.06 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.01 -0.06 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 0.09"/></geometry>
    </collision>
  </link>
</robot>
