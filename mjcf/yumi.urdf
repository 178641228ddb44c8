<?xml version="1.0"?>
<!--
  ABB YuMi IRB 14000 with two servo grippers, for htamp (kinematics, collision checking, planning).
  Authored from /work/shared/yumi/facts.md (numbers re-derived there), sources:
    * joint frames, mount, link frames, gripper: OrebroUniversity/yumi (BSD) master fb7f57d,
      yumi_description/urdf/yumi.xacro and urdf/Grippers/yumi_servo_gripper.xacro (numbers only, no meshes);
    * joint_3 origin x = -0.0405 (ABB) instead of Orebro's -0.04188: ABB RobotStudio poses via
      rpiRobotics/yumi-ik unit_tests/compare_to_robotstudio.m (facts 3);
    * joint limits and speeds: ABB datasheet values, agreed by Orebro, WRS and rpiRobotics (facts 4);
    * body boxes: wanweiwei07/wrs robot_sim/robots/yumi/yumi.py (MIT), extended to the foot bottom (facts 5);
    * link collision primitives: fitted here to the Orebro coarse-mesh bounding boxes (facts 6);
    * TCP (114.2 mm along tool0 z), gripper mass/CoG/inertia: ABB RAPID tooldata via lsurobotics/duplo (facts 7).
  ESTIMATES (no source): every effort except the fingers' 20 N, joint damping, link masses and inertias
  (solid boxes of the mesh bounding boxes at the vertex centroid; total robot ~38 kg), finger speed 0.025 m/s.

  Joint order along each arm is ABB 1, 2, 7, 3, 4, 5, 6 (facts 0); links are numbered in chain order
  (yumi_link_1 .. yumi_link_7). Suffix _r = robot's right (-Y), _l = left (+Y).
  Frames: yumi_flange_X = ABB tool0 = gripper base (link_7 + 7 mm, rotated pi about z);
          yumi_tcp_X = flange + 0.1142 m along z. Fingers: gripper_X_joint (0 = closed .. 0.025 m open,
          opening gap = 2 q) and its mimic gripper_X_joint_m.

  CAPSULE CONVENTION. URDF has no capsule. A capsule is written as a <collision name="capsule:NAME"> cylinder
  (the straight part, axis = z of its origin) plus two <collision name="capsule:NAME:cap"> spheres of the same
  radius at the cylinder's end centres. Standard URDF tools therefore see exactly the capsule's volume;
  htamp's RobotModel reads the "capsule:NAME" cylinder as one Capsule shape and skips the ":cap" spheres.
  mjcf/yumi.xml uses native capsules with the same geometry.

  Keep in step with mjcf/yumi.xml: tests/geometry checks that the two agree (FK to 1e-6).
-->
<robot name="yumi">
  <link name="world"/>
  <!-- Orebro: world -> yumi_base_link is +0.1 m in z, so the feet (body z = -0.1) rest on world z = 0 (facts 5). -->
  <joint name="yumi_base_link_joint" type="fixed"><parent link="world"/><child link="yumi_base_link"/><origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
  <link name="yumi_base_link"/>
  <joint name="yumi_base_link_to_body" type="fixed"><parent link="yumi_base_link"/><child link="yumi_body"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <!-- Body boxes: WRS primitives (facts 5), base plate, column and feet extended down to the foot bottom at z = -0.1. -->
  <link name="yumi_body">
    <inertial><origin xyz="-0.15 0 0.17" rpy="0 0 0"/><mass value="25.8"/><inertia ixx="1.0432703" ixy="0" ixz="0" iyy="1.22992255" iyz="0" izz="0.87121655"/></inertial>
    <collision name="base_plate"><origin xyz="-0.2 0 -0.01" rpy="0 0 0"/><geometry><box size="0.32 0.4 0.18"/></geometry></collision>
    <collision name="column"><origin xyz="-0.24 0 0.19" rpy="0 0 0"/><geometry><box size="0.24 0.25 0.58"/></geometry></collision>
    <collision name="shoulders"><origin xyz="-0.07 0 0.4" rpy="0 0 0"/><geometry><box size="0.15 0.25 0.12"/></geometry></collision>
    <collision name="foot_l"><origin xyz="0 0.145 -0.02" rpy="0 0 0"/><geometry><box size="0.27 0.11 0.16"/></geometry></collision>
    <collision name="foot_r"><origin xyz="0 -0.145 -0.02" rpy="0 0 0"/><geometry><box size="0.27 0.11 0.16"/></geometry></collision>
  </link>

  <!-- ===================== right arm (-Y side) ===================== -->
  <!-- chain joint 1 = ABB axis 1 -->
  <joint name="yumi_joint_1_r" type="revolute"><parent link="yumi_body"/><child link="yumi_link_1_r"/><origin xyz="0.05355 -0.0725 0.41492" rpy="-0.9795 -0.5682 -2.3155"/><axis xyz="0 0 1"/><limit lower="-2.94088" upper="2.94088" velocity="3.141593" effort="30"/><dynamics damping="25"/></joint>
  <link name="yumi_link_1_r">
    <inertial><origin xyz="0.019 -0.03 0.078" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.005225125" ixy="0" ixz="0" iyy="0.005225125" iyz="0" izz="0.0049"/></inertial>
    <collision name="tube"><origin xyz="0.009 -0.008 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
    <collision name="housing"><origin xyz="0.03 -0.008 0.1" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.14"/></geometry></collision>
  </link>
  <!-- chain joint 2 = ABB axis 2 -->
  <joint name="yumi_joint_2_r" type="revolute"><parent link="yumi_link_1_r"/><child link="yumi_link_2_r"/><origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-2.504547" upper="0.759218" velocity="3.141593" effort="30"/><dynamics damping="25"/></joint>
  <link name="yumi_link_2_r">
    <inertial><origin xyz="-0.016 0.07 -0.011" rpy="0 0 0"/><mass value="1.3"/><inertia ixx="0.007178708" ixy="0" ixz="0" iyy="0.003803908" iyz="0" izz="0.007207417"/></inertial>
    <collision name="housing"><origin xyz="0 0 -0.012" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.132"/></geometry></collision>
    <collision name="capsule:tube"><origin xyz="-0.015 0.0615 0" rpy="-1.5707963267948966 0 0.23923159996366056"/><geometry><cylinder radius="0.05" length="0.126605687076"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="-0.03 0.123 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <!-- chain joint 3 = ABB axis 7 -->
  <joint name="yumi_joint_7_r" type="revolute"><parent link="yumi_link_2_r"/><child link="yumi_link_3_r"/><origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-2.94088" upper="2.94088" velocity="3.141593" effort="20"/><dynamics damping="12"/></joint>
  <link name="yumi_link_3_r">
    <inertial><origin xyz="-0.022 -0.023 0.051" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.002688167" ixy="0" ixz="0" iyy="0.002908167" iyz="0" izz="0.002908167"/></inertial>
    <collision name="tube"><origin xyz="-0.02 -0.015 0.03935" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.0787"/></geometry></collision>
    <collision name="housing"><origin xyz="-0.0405 -0.0155 0.07873" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.048" length="0.127"/></geometry></collision>
  </link>
  <!-- chain joint 4 = ABB axis 3 (ABB -0.0405, not Orebro -0.04188; facts 3) -->
  <joint name="yumi_joint_3_r" type="revolute"><parent link="yumi_link_3_r"/><child link="yumi_link_4_r"/><origin xyz="-0.0405 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/><axis xyz="0 0 1"/><limit lower="-2.155482" upper="1.396263" velocity="3.141593" effort="20"/><dynamics damping="12"/></joint>
  <link name="yumi_link_4_r">
    <inertial><origin xyz="0.023 0.068 -0.016" rpy="0 0 0"/><mass value="0.9"/><inertia ixx="0.004593375" ixy="0" ixz="0" iyy="0.002517375" iyz="0" izz="0.00472935"/></inertial>
    <collision name="housing"><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.126"/></geometry></collision>
    <collision name="capsule:tube"><origin xyz="0.02025 0.0575 0" rpy="-1.5707963267948966 0 -0.3386101759794592"/><geometry><cylinder radius="0.05" length="0.121923131521"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0.0405 0.115 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <!-- chain joint 5 = ABB axis 4 -->
  <joint name="yumi_joint_4_r" type="revolute"><parent link="yumi_link_4_r"/><child link="yumi_link_5_r"/><origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-5.061455" upper="5.061455" velocity="6.981317" effort="10"/><dynamics damping="5"/></joint>
  <link name="yumi_link_5_r">
    <inertial><origin xyz="-0.01 -0.027 0.057" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.0014984" ixy="0" ixz="0" iyy="0.00138125" iyz="0" izz="0.00113725"/></inertial>
    <collision name="tube"><origin xyz="-0.0085 -0.014 0.0502" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1004"/></geometry></collision>
    <collision name="housing"><origin xyz="-0.027 -0.014 0.10039" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.035" length="0.112"/></geometry></collision>
  </link>
  <!-- chain joint 6 = ABB axis 5 -->
  <joint name="yumi_joint_5_r" type="revolute"><parent link="yumi_link_5_r"/><child link="yumi_link_6_r"/><origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-1.53589" upper="2.408554" velocity="6.981317" effort="6"/><dynamics damping="3"/></joint>
  <link name="yumi_link_6_r">
    <inertial><origin xyz="0.014 -0.012 -0.013" rpy="0 0 0"/><mass value="0.35"/><inertia ixx="0.000543579" ixy="0" ixz="0" iyy="0.000561167" iyz="0" izz="0.000589312"/></inertial>
    <collision name="wrist"><origin xyz="0.017 -0.0165 -0.02" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <!-- chain joint 7 = ABB axis 6 -->
  <joint name="yumi_joint_6_r" type="revolute"><parent link="yumi_link_6_r"/><child link="yumi_link_7_r"/><origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-3.996804" upper="3.996804" velocity="6.981317" effort="4"/><dynamics damping="2"/></joint>
  <link name="yumi_link_7_r">
    <inertial><origin xyz="0 0 0.00075" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="1.8839e-05" ixy="0" ixz="0" iyy="1.8839e-05" iyz="0" izz="3.3075e-05"/></inertial>
    <collision name="disc"><origin xyz="0 0 0.00075" rpy="0 0 0"/><geometry><cylinder radius="0.0315" length="0.0235"/></geometry></collision>
  </link>
  <!-- flange = ABB tool0 = gripper base (facts 3, 7) -->
  <joint name="yumi_flange_joint_r" type="fixed"><parent link="yumi_link_7_r"/><child link="yumi_flange_r"/><origin xyz="0 0 0.007" rpy="0 0 3.141592653589793"/></joint>
  <link name="yumi_flange_r">
    <!-- gripper body: ABB tooldata mass 0.215 kg, CoG and inertia (facts 7) minus two 0.01 kg fingers (estimate) -->
    <inertial><origin xyz="0.0087 0.0123 0.0492" rpy="0 0 0"/><mass value="0.195"/><inertia ixx="0.00021" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="9e-05"/></inertial>
    <collision name="gripper_body"><origin xyz="0 0 0.04655" rpy="0 0 0"/><geometry><box size="0.0832 0.069 0.0931"/></geometry></collision>
  </link>
  <!-- TCP: ABB RAPID tooldata, 114.2 mm along tool0 z, no rotation (facts 7) -->
  <joint name="yumi_tcp_joint_r" type="fixed"><parent link="yumi_flange_r"/><child link="yumi_tcp_r"/><origin xyz="0 0 0.1142" rpy="0 0 0"/></joint>
  <link name="yumi_tcp_r"/>
  <joint name="gripper_r_joint" type="prismatic"><parent link="yumi_flange_r"/><child link="gripper_r_finger_r"/><origin xyz="0 -0.0065 0.0837" rpy="0 0 0"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.025" velocity="0.025" effort="20"/><dynamics damping="20"/></joint>
  <link name="gripper_r_finger_r">
    <inertial><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="2.645e-06" ixy="0" ixz="0" iyy="2.37e-06" iyz="0" izz="4.74e-07"/></inertial>
    <collision name="finger"><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><geometry><box size="0.0109 0.0212 0.0522"/></geometry></collision>
  </link>
  <joint name="gripper_r_joint_m" type="prismatic"><parent link="yumi_flange_r"/><child link="gripper_r_finger_l"/><origin xyz="0 0.0065 0.0837" rpy="0 0 3.141592653589793"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.025" velocity="0.025" effort="20"/><dynamics damping="20"/><mimic joint="gripper_r_joint" multiplier="1" offset="0"/></joint>
  <link name="gripper_r_finger_l">
    <inertial><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="2.645e-06" ixy="0" ixz="0" iyy="2.37e-06" iyz="0" izz="4.74e-07"/></inertial>
    <collision name="finger"><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><geometry><box size="0.0109 0.0212 0.0522"/></geometry></collision>
  </link>

  <!-- ===================== left arm (+Y side) ===================== -->
  <!-- chain joint 1 = ABB axis 1 -->
  <joint name="yumi_joint_1_l" type="revolute"><parent link="yumi_body"/><child link="yumi_link_1_l"/><origin xyz="0.05355 0.0725 0.41492" rpy="0.9781 -0.5716 2.318"/><axis xyz="0 0 1"/><limit lower="-2.94088" upper="2.94088" velocity="3.141593" effort="30"/><dynamics damping="25"/></joint>
  <link name="yumi_link_1_l">
    <inertial><origin xyz="0.019 -0.03 0.078" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.005225125" ixy="0" ixz="0" iyy="0.005225125" iyz="0" izz="0.0049"/></inertial>
    <collision name="tube"><origin xyz="0.009 -0.008 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
    <collision name="housing"><origin xyz="0.03 -0.008 0.1" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.14"/></geometry></collision>
  </link>
  <!-- chain joint 2 = ABB axis 2 -->
  <joint name="yumi_joint_2_l" type="revolute"><parent link="yumi_link_1_l"/><child link="yumi_link_2_l"/><origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-2.504547" upper="0.759218" velocity="3.141593" effort="30"/><dynamics damping="25"/></joint>
  <link name="yumi_link_2_l">
    <inertial><origin xyz="-0.016 0.07 -0.011" rpy="0 0 0"/><mass value="1.3"/><inertia ixx="0.007178708" ixy="0" ixz="0" iyy="0.003803908" iyz="0" izz="0.007207417"/></inertial>
    <collision name="housing"><origin xyz="0 0 -0.012" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.132"/></geometry></collision>
    <collision name="capsule:tube"><origin xyz="-0.015 0.0615 0" rpy="-1.5707963267948966 0 0.23923159996366056"/><geometry><cylinder radius="0.05" length="0.126605687076"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="-0.03 0.123 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <!-- chain joint 3 = ABB axis 7 -->
  <joint name="yumi_joint_7_l" type="revolute"><parent link="yumi_link_2_l"/><child link="yumi_link_3_l"/><origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-2.94088" upper="2.94088" velocity="3.141593" effort="20"/><dynamics damping="12"/></joint>
  <link name="yumi_link_3_l">
    <inertial><origin xyz="-0.022 -0.023 0.051" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.002688167" ixy="0" ixz="0" iyy="0.002908167" iyz="0" izz="0.002908167"/></inertial>
    <collision name="tube"><origin xyz="-0.02 -0.015 0.03935" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.0787"/></geometry></collision>
    <collision name="housing"><origin xyz="-0.0405 -0.0155 0.07873" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.048" length="0.127"/></geometry></collision>
  </link>
  <!-- chain joint 4 = ABB axis 3 (ABB -0.0405, not Orebro -0.04188; facts 3) -->
  <joint name="yumi_joint_3_l" type="revolute"><parent link="yumi_link_3_l"/><child link="yumi_link_4_l"/><origin xyz="-0.0405 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/><axis xyz="0 0 1"/><limit lower="-2.155482" upper="1.396263" velocity="3.141593" effort="20"/><dynamics damping="12"/></joint>
  <link name="yumi_link_4_l">
    <inertial><origin xyz="0.023 0.068 -0.016" rpy="0 0 0"/><mass value="0.9"/><inertia ixx="0.004593375" ixy="0" ixz="0" iyy="0.002517375" iyz="0" izz="0.00472935"/></inertial>
    <collision name="housing"><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.126"/></geometry></collision>
    <collision name="capsule:tube"><origin xyz="0.02025 0.0575 0" rpy="-1.5707963267948966 0 -0.3386101759794592"/><geometry><cylinder radius="0.05" length="0.121923131521"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="capsule:tube:cap"><origin xyz="0.0405 0.115 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <!-- chain joint 5 = ABB axis 4 -->
  <joint name="yumi_joint_4_l" type="revolute"><parent link="yumi_link_4_l"/><child link="yumi_link_5_l"/><origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-5.061455" upper="5.061455" velocity="6.981317" effort="10"/><dynamics damping="5"/></joint>
  <link name="yumi_link_5_l">
    <inertial><origin xyz="-0.01 -0.027 0.057" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.0014984" ixy="0" ixz="0" iyy="0.00138125" iyz="0" izz="0.00113725"/></inertial>
    <collision name="tube"><origin xyz="-0.0085 -0.014 0.0502" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1004"/></geometry></collision>
    <collision name="housing"><origin xyz="-0.027 -0.014 0.10039" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.035" length="0.112"/></geometry></collision>
  </link>
  <!-- chain joint 6 = ABB axis 5 -->
  <joint name="yumi_joint_5_l" type="revolute"><parent link="yumi_link_5_l"/><child link="yumi_link_6_l"/><origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-1.53589" upper="2.408554" velocity="6.981317" effort="6"/><dynamics damping="3"/></joint>
  <link name="yumi_link_6_l">
    <inertial><origin xyz="0.014 -0.012 -0.013" rpy="0 0 0"/><mass value="0.35"/><inertia ixx="0.000543579" ixy="0" ixz="0" iyy="0.000561167" iyz="0" izz="0.000589312"/></inertial>
    <collision name="wrist"><origin xyz="0.017 -0.0165 -0.02" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <!-- chain joint 7 = ABB axis 6 -->
  <joint name="yumi_joint_6_l" type="revolute"><parent link="yumi_link_6_l"/><child link="yumi_link_7_l"/><origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-3.996804" upper="3.996804" velocity="6.981317" effort="4"/><dynamics damping="2"/></joint>
  <link name="yumi_link_7_l">
    <inertial><origin xyz="0 0 0.00075" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="1.8839e-05" ixy="0" ixz="0" iyy="1.8839e-05" iyz="0" izz="3.3075e-05"/></inertial>
    <collision name="disc"><origin xyz="0 0 0.00075" rpy="0 0 0"/><geometry><cylinder radius="0.0315" length="0.0235"/></geometry></collision>
  </link>
  <!-- flange = ABB tool0 = gripper base (facts 3, 7) -->
  <joint name="yumi_flange_joint_l" type="fixed"><parent link="yumi_link_7_l"/><child link="yumi_flange_l"/><origin xyz="0 0 0.007" rpy="0 0 3.141592653589793"/></joint>
  <link name="yumi_flange_l">
    <!-- gripper body: ABB tooldata mass 0.215 kg, CoG and inertia (facts 7) minus two 0.01 kg fingers (estimate) -->
    <inertial><origin xyz="0.0087 0.0123 0.0492" rpy="0 0 0"/><mass value="0.195"/><inertia ixx="0.00021" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="9e-05"/></inertial>
    <collision name="gripper_body"><origin xyz="0 0 0.04655" rpy="0 0 0"/><geometry><box size="0.0832 0.069 0.0931"/></geometry></collision>
  </link>
  <!-- TCP: ABB RAPID tooldata, 114.2 mm along tool0 z, no rotation (facts 7) -->
  <joint name="yumi_tcp_joint_l" type="fixed"><parent link="yumi_flange_l"/><child link="yumi_tcp_l"/><origin xyz="0 0 0.1142" rpy="0 0 0"/></joint>
  <link name="yumi_tcp_l"/>
  <joint name="gripper_l_joint" type="prismatic"><parent link="yumi_flange_l"/><child link="gripper_l_finger_r"/><origin xyz="0 -0.0065 0.0837" rpy="0 0 0"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.025" velocity="0.025" effort="20"/><dynamics damping="20"/></joint>
  <link name="gripper_l_finger_r">
    <inertial><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="2.645e-06" ixy="0" ixz="0" iyy="2.37e-06" iyz="0" izz="4.74e-07"/></inertial>
    <collision name="finger"><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><geometry><box size="0.0109 0.0212 0.0522"/></geometry></collision>
  </link>
  <joint name="gripper_l_joint_m" type="prismatic"><parent link="yumi_flange_l"/><child link="gripper_l_finger_l"/><origin xyz="0 0.0065 0.0837" rpy="0 0 3.141592653589793"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.025" velocity="0.025" effort="20"/><dynamics damping="20"/><mimic joint="gripper_l_joint" multiplier="1" offset="0"/></joint>
  <link name="gripper_l_finger_l">
    <inertial><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="2.645e-06" ixy="0" ixz="0" iyy="2.37e-06" iyz="0" izz="4.74e-07"/></inertial>
    <collision name="finger"><origin xyz="-0.00545 0.0061 0.0261" rpy="0 0 0"/><geometry><box size="0.0109 0.0212 0.0522"/></geometry></collision>
  </link>
</robot>
