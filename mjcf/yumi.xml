<!--
  ABB YuMi IRB 14000 with two servo grippers, a table and a floor, for MuJoCo 2.2 (htamp physics harness).
  Same kinematic tree, frames and collision primitives as mjcf/yumi.urdf (FK agrees to 1e-6: tests/geometry);
  the sources of every number are named at the top of yumi.urdf (all from /work/shared/yumi/facts.md).
  Bodies are named like the URDF links; sites flange_X = ABB tool0, tcp_X = tool0 + 0.1142 m along z.
  Capsules here are native; in the URDF they are a cylinder plus two spheres (convention in yumi.urdf).

  ESTIMATES (no source): masses and inertias except the gripper's (ABB tooldata, 0.215 kg with fingers),
  joint damping, armature, servo gains and force limits (arm 4..30 N m; gripper servo 20 N, the URDF effort and
  the Smart Gripper's quoted maximum: with the coupling each jaw presses a held part with 10 N). No gravity compensation (MuJoCo 2.2 has no gravcomp): the position servos hold the arms
  with a small sag; a controller may add qfrc_applied = gravity torques for exact tracking.

  COMPOSITION (how a scene builder adds objects). This file is self-contained (no include, no mesh or texture
  files), so its text can be used anywhere:
    1. read this file as a string;
    2. insert the object <body> elements (and any <asset> they need as a separate <asset> block, and any
       inactive <equality><weld .../></equality> for grasps, after </worldbody>) in place of the comment line
       "htamp:objects" just before </worldbody>;
    3. objects with free joints add 7 qpos each after the robot's 18: extend or drop the "home" key;
    4. write the string to any file and mj_loadXML it.
  Contact bits: robot geoms contype 2 / conaffinity 1; give objects the defaults (contype 1, conaffinity 1) so
  they touch the robot, the table, the floor and each other.

  Layout: world z = 0 is the floor; the robot's feet rest on it (yumi_base_link is 0.1 m up, facts 5). The table
  is a box in front of the feet whose top is at body-frame z = 0 (world z = 0.1), where WRS's YuMi model
  (wanweiwei07/wrs, robot_sim/robots/yumi/yumi.py) puts its table surface; top-down grasps with the TCP between
  world z 0.1 and 0.4 are reachable over x 0.25 .. 0.55 (geometry/yumi_constants.h has the numbers).

  Actuators (16, in this order): left arm joints in chain order, left gripper (gripper_l_joint), right arm, right
  gripper. Each is a position servo named like its joint; gripper ctrl = opening per finger (0 closed .. 0.025 m
  open). The second finger (gripper_X_joint_m) has no actuator: an equality "gripper_X_mimic" couples it to the
  first, as the URDF's mimic joint does.
-->
<mujoco model="yumi">
  <compiler angle="radian" autolimits="true"/>
  <!-- elliptic cone + impratio 10: friction grasps slip ~1 mm instead of ~14 mm (shared/notes/deps.md) -->
  <option timestep="0.002" gravity="0 0 -9.81" cone="elliptic" impratio="10"/>
  <!-- room for a few dozen resting objects; larger values cost load time (nstack grows with njmax squared) -->
  <size njmax="1000" nconmax="300"/>
  <visual><global offwidth="1280" offheight="960"/></visual>

  <default>
    <!-- Robot geoms: contype 2 / conaffinity 1 -> they touch the world, the table and objects (contype 1)
         but not each other: self-collision is the planner's job (FCL), not the simulator's. -->
    <default class="robot">
      <geom contype="2" conaffinity="1" rgba="0.82 0.82 0.80 1"/>
      <default class="gripper"><geom rgba="0.25 0.25 0.27 1"/></default>
      <!-- finger pads: friction 1, torsional friction (condim 4) so a pinched part does not spin -->
      <default class="finger"><geom rgba="0.35 0.35 0.38 1" condim="4" friction="1 0.005 0.0001"/></default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.30 0.32 0.35" rgb2="0.22 0.24 0.26" width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="table" rgba="0.72 0.62 0.48 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0.6 -0.8 2.2" dir="-0.2 0.35 -1" diffuse="0.7 0.7 0.7" specular="0.2 0.2 0.2" directional="true"/>
    <light name="fill" pos="-0.5 0.8 2.0" dir="0.3 -0.3 -1" diffuse="0.35 0.35 0.35" specular="0 0 0" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.05" material="floor"/>
    <!-- table: top at z = 0.1, x 0.16 .. 0.76, y -0.5 .. 0.5 (geometry/yumi_constants.h) -->
    <geom name="table" type="box" pos="0.46 0 0.05" size="0.3 0.5 0.05" material="table"/>

    <body name="yumi_base_link" pos="0 0 0.1">
      <body name="yumi_body" childclass="robot">
        <inertial pos="-0.15 0 0.17" mass="25.8" diaginertia="1.0432703 1.22992255 0.87121655"/>
        <geom name="yumi_body_base_plate" type="box" pos="-0.2 0 -0.01" size="0.16 0.2 0.09"/>
        <geom name="yumi_body_column" type="box" pos="-0.24 0 0.19" size="0.12 0.125 0.29"/>
        <geom name="yumi_body_shoulders" type="box" pos="-0.07 0 0.4" size="0.075 0.125 0.06"/>
        <geom name="yumi_body_foot_l" type="box" pos="0 0.145 -0.02" size="0.135 0.055 0.08"/>
        <geom name="yumi_body_foot_r" type="box" pos="0 -0.145 -0.02" size="0.135 0.055 0.08"/>
        <!-- left (+Y) arm, chain order ABB 1, 2, 7, 3, 4, 5, 6 -->
        <body name="yumi_link_1_l" pos="0.05355 0.0725 0.41492" quat="0.217632359819185 0.408480280106656 0.313436734368763 0.829178768584776">
          <inertial pos="0.019 -0.03 0.078" mass="1.5" diaginertia="0.005225125 0.005225125 0.0049"/>
          <joint name="yumi_joint_1_l" axis="0 0 1" range="-2.94088 2.94088" damping="25" armature="0.1"/>
          <geom name="yumi_link_1_l_tube" type="cylinder" pos="0.009 -0.008 0.05" size="0.06 0.05"/>
          <geom name="yumi_link_1_l_housing" type="cylinder" pos="0.03 -0.008 0.1" quat="0.707106781186548 0.707106781186547 0 0" size="0.05 0.07"/>
          <body name="yumi_link_2_l" pos="0.03 0 0.1" quat="0.707106781186548 0.707106781186547 0 0">
            <inertial pos="-0.016 0.07 -0.011" mass="1.3" diaginertia="0.007178708 0.003803908 0.007207417"/>
            <joint name="yumi_joint_2_l" axis="0 0 1" range="-2.504547 0.759218" damping="25" armature="0.1"/>
            <geom name="yumi_link_2_l_housing" type="cylinder" pos="0 0 -0.012" size="0.048 0.066"/>
            <geom name="yumi_link_2_l_tube" type="capsule" fromto="0 0 0 -0.03 0.123 0" size="0.05"/>
            <body name="yumi_link_3_l" pos="-0.03 0.17283 0" quat="0.707106781186548 -0.707106781186547 0 0">
              <inertial pos="-0.022 -0.023 0.051" mass="1" diaginertia="0.002688167 0.002908167 0.002908167"/>
              <joint name="yumi_joint_7_l" axis="0 0 1" range="-2.94088 2.94088" damping="12" armature="0.05"/>
              <geom name="yumi_link_3_l_tube" type="cylinder" pos="-0.02 -0.015 0.03935" size="0.05 0.03935"/>
              <geom name="yumi_link_3_l_housing" type="cylinder" pos="-0.0405 -0.0155 0.07873" quat="0.707106781186548 0.707106781186547 0 0" size="0.048 0.0635"/>
              <body name="yumi_link_4_l" pos="-0.0405 0 0.07873" quat="0.5 0.5 -0.5 0.5">
                <inertial pos="0.023 0.068 -0.016" mass="0.9" diaginertia="0.004593375 0.002517375 0.00472935"/>
                <joint name="yumi_joint_3_l" axis="0 0 1" range="-2.155482 1.396263" damping="12" armature="0.05"/>
                <geom name="yumi_link_4_l_housing" type="cylinder" pos="0 0 -0.015" size="0.048 0.063"/>
                <geom name="yumi_link_4_l_tube" type="capsule" fromto="0 0 0 0.0405 0.115 0" size="0.05"/>
                <body name="yumi_link_5_l" pos="0.0405 0.16461 0" quat="0.707106781186548 -0.707106781186547 0 0">
                  <inertial pos="-0.01 -0.027 0.057" mass="0.6" diaginertia="0.0014984 0.00138125 0.00113725"/>
                  <joint name="yumi_joint_4_l" axis="0 0 1" range="-5.061455 5.061455" damping="5" armature="0.02"/>
                  <geom name="yumi_link_5_l_tube" type="cylinder" pos="-0.0085 -0.014 0.0502" size="0.05 0.0502"/>
                  <geom name="yumi_link_5_l_housing" type="cylinder" pos="-0.027 -0.014 0.10039" quat="0.707106781186548 0.707106781186547 0 0" size="0.035 0.056"/>
                  <body name="yumi_link_6_l" pos="-0.027 0 0.10039" quat="0.707106781186548 0.707106781186547 0 0">
                    <inertial pos="0.014 -0.012 -0.013" mass="0.35" diaginertia="0.000543579 0.000561167 0.000589312"/>
                    <joint name="yumi_joint_5_l" axis="0 0 1" range="-1.53589 2.408554" damping="3" armature="0.02"/>
                    <geom name="yumi_link_6_l_wrist" type="sphere" pos="0.017 -0.0165 -0.02" size="0.055"/>
                    <body name="yumi_link_7_l" pos="0.027 0.029 0" quat="0.707106781186548 -0.707106781186547 0 0">
                      <inertial pos="0 0 0.00075" mass="0.05" diaginertia="1.8839e-05 1.8839e-05 3.3075e-05"/>
                      <joint name="yumi_joint_6_l" axis="0 0 1" range="-3.996804 3.996804" damping="2" armature="0.02"/>
                      <geom name="yumi_link_7_l_disc" type="cylinder" pos="0 0 0.00075" size="0.0315 0.01175"/>
                      <body name="yumi_flange_l" pos="0 0 0.007" quat="0 0 0 1">
                        <inertial pos="0.0087 0.0123 0.0492" mass="0.195" diaginertia="0.00021 0.00024 9e-05"/>
                        <site name="flange_l" size="0.005" rgba="1 0 0 1"/>
                        <site name="tcp_l" pos="0 0 0.1142" size="0.005" rgba="0 1 0 1"/>
                        <geom name="yumi_flange_l_gripper_body" class="gripper" type="box" pos="0 0 0.04655" size="0.0416 0.0345 0.04655"/>
                        <body name="gripper_l_finger_r" pos="0 -0.0065 0.0837">
                          <inertial pos="-0.00545 0.0061 0.0261" mass="0.01" diaginertia="2.645e-06 2.37e-06 4.74e-07"/>
                          <joint name="gripper_l_joint" type="slide" axis="-1 0 0" range="0 0.025" damping="20" armature="0.05"/>
                          <geom name="gripper_l_finger_r_finger" class="finger" type="box" pos="-0.00545 0.0061 0.0261" size="0.00545 0.0106 0.0261"/>
                        </body>
                        <body name="gripper_l_finger_l" pos="0 0.0065 0.0837" quat="0 0 0 1">
                          <inertial pos="-0.00545 0.0061 0.0261" mass="0.01" diaginertia="2.645e-06 2.37e-06 4.74e-07"/>
                          <joint name="gripper_l_joint_m" type="slide" axis="-1 0 0" range="0 0.025" damping="20" armature="0.05"/>
                          <geom name="gripper_l_finger_l_finger" class="finger" type="box" pos="-0.00545 0.0061 0.0261" size="0.00545 0.0106 0.0261"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <!-- right (-Y) arm, chain order ABB 1, 2, 7, 3, 4, 5, 6 -->
        <body name="yumi_link_1_r" pos="0.05355 -0.0725 0.41492" quat="0.219254576347175 -0.407796360393671 0.314289828223276 -0.828765022835713">
          <inertial pos="0.019 -0.03 0.078" mass="1.5" diaginertia="0.005225125 0.005225125 0.0049"/>
          <joint name="yumi_joint_1_r" axis="0 0 1" range="-2.94088 2.94088" damping="25" armature="0.1"/>
          <geom name="yumi_link_1_r_tube" type="cylinder" pos="0.009 -0.008 0.05" size="0.06 0.05"/>
          <geom name="yumi_link_1_r_housing" type="cylinder" pos="0.03 -0.008 0.1" quat="0.707106781186548 0.707106781186547 0 0" size="0.05 0.07"/>
          <body name="yumi_link_2_r" pos="0.03 0 0.1" quat="0.707106781186548 0.707106781186547 0 0">
            <inertial pos="-0.016 0.07 -0.011" mass="1.3" diaginertia="0.007178708 0.003803908 0.007207417"/>
            <joint name="yumi_joint_2_r" axis="0 0 1" range="-2.504547 0.759218" damping="25" armature="0.1"/>
            <geom name="yumi_link_2_r_housing" type="cylinder" pos="0 0 -0.012" size="0.048 0.066"/>
            <geom name="yumi_link_2_r_tube" type="capsule" fromto="0 0 0 -0.03 0.123 0" size="0.05"/>
            <body name="yumi_link_3_r" pos="-0.03 0.17283 0" quat="0.707106781186548 -0.707106781186547 0 0">
              <inertial pos="-0.022 -0.023 0.051" mass="1" diaginertia="0.002688167 0.002908167 0.002908167"/>
              <joint name="yumi_joint_7_r" axis="0 0 1" range="-2.94088 2.94088" damping="12" armature="0.05"/>
              <geom name="yumi_link_3_r_tube" type="cylinder" pos="-0.02 -0.015 0.03935" size="0.05 0.03935"/>
              <geom name="yumi_link_3_r_housing" type="cylinder" pos="-0.0405 -0.0155 0.07873" quat="0.707106781186548 0.707106781186547 0 0" size="0.048 0.0635"/>
              <body name="yumi_link_4_r" pos="-0.0405 0 0.07873" quat="0.5 0.5 -0.5 0.5">
                <inertial pos="0.023 0.068 -0.016" mass="0.9" diaginertia="0.004593375 0.002517375 0.00472935"/>
                <joint name="yumi_joint_3_r" axis="0 0 1" range="-2.155482 1.396263" damping="12" armature="0.05"/>
                <geom name="yumi_link_4_r_housing" type="cylinder" pos="0 0 -0.015" size="0.048 0.063"/>
                <geom name="yumi_link_4_r_tube" type="capsule" fromto="0 0 0 0.0405 0.115 0" size="0.05"/>
                <body name="yumi_link_5_r" pos="0.0405 0.16461 0" quat="0.707106781186548 -0.707106781186547 0 0">
                  <inertial pos="-0.01 -0.027 0.057" mass="0.6" diaginertia="0.0014984 0.00138125 0.00113725"/>
                  <joint name="yumi_joint_4_r" axis="0 0 1" range="-5.061455 5.061455" damping="5" armature="0.02"/>
                  <geom name="yumi_link_5_r_tube" type="cylinder" pos="-0.0085 -0.014 0.0502" size="0.05 0.0502"/>
                  <geom name="yumi_link_5_r_housing" type="cylinder" pos="-0.027 -0.014 0.10039" quat="0.707106781186548 0.707106781186547 0 0" size="0.035 0.056"/>
                  <body name="yumi_link_6_r" pos="-0.027 0 0.10039" quat="0.707106781186548 0.707106781186547 0 0">
                    <inertial pos="0.014 -0.012 -0.013" mass="0.35" diaginertia="0.000543579 0.000561167 0.000589312"/>
                    <joint name="yumi_joint_5_r" axis="0 0 1" range="-1.53589 2.408554" damping="3" armature="0.02"/>
                    <geom name="yumi_link_6_r_wrist" type="sphere" pos="0.017 -0.0165 -0.02" size="0.055"/>
                    <body name="yumi_link_7_r" pos="0.027 0.029 0" quat="0.707106781186548 -0.707106781186547 0 0">
                      <inertial pos="0 0 0.00075" mass="0.05" diaginertia="1.8839e-05 1.8839e-05 3.3075e-05"/>
                      <joint name="yumi_joint_6_r" axis="0 0 1" range="-3.996804 3.996804" damping="2" armature="0.02"/>
                      <geom name="yumi_link_7_r_disc" type="cylinder" pos="0 0 0.00075" size="0.0315 0.01175"/>
                      <body name="yumi_flange_r" pos="0 0 0.007" quat="0 0 0 1">
                        <inertial pos="0.0087 0.0123 0.0492" mass="0.195" diaginertia="0.00021 0.00024 9e-05"/>
                        <site name="flange_r" size="0.005" rgba="1 0 0 1"/>
                        <site name="tcp_r" pos="0 0 0.1142" size="0.005" rgba="0 1 0 1"/>
                        <geom name="yumi_flange_r_gripper_body" class="gripper" type="box" pos="0 0 0.04655" size="0.0416 0.0345 0.04655"/>
                        <body name="gripper_r_finger_r" pos="0 -0.0065 0.0837">
                          <inertial pos="-0.00545 0.0061 0.0261" mass="0.01" diaginertia="2.645e-06 2.37e-06 4.74e-07"/>
                          <joint name="gripper_r_joint" type="slide" axis="-1 0 0" range="0 0.025" damping="20" armature="0.05"/>
                          <geom name="gripper_r_finger_r_finger" class="finger" type="box" pos="-0.00545 0.0061 0.0261" size="0.00545 0.0106 0.0261"/>
                        </body>
                        <body name="gripper_r_finger_l" pos="0 0.0065 0.0837" quat="0 0 0 1">
                          <inertial pos="-0.00545 0.0061 0.0261" mass="0.01" diaginertia="2.645e-06 2.37e-06 4.74e-07"/>
                          <joint name="gripper_r_joint_m" type="slide" axis="-1 0 0" range="0 0.025" damping="20" armature="0.05"/>
                          <geom name="gripper_r_finger_l_finger" class="finger" type="box" pos="-0.00545 0.0061 0.0261" size="0.00545 0.0106 0.0261"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <!-- htamp:objects (a scene builder inserts object bodies here, just before </worldbody>) -->
  </worldbody>

  <!-- The Smart Gripper moves both fingers with one servo (the URDF's mimic joint): the second finger follows
       the first through a joint coupling, so a closing gripper centres the part between its jaws. -->
  <equality>
    <joint name="gripper_l_mimic" joint1="gripper_l_joint_m" joint2="gripper_l_joint" polycoef="0 1 0 0 0" solref="0.008 1" solimp="0.99 0.999 0.001"/>
    <joint name="gripper_r_mimic" joint1="gripper_r_joint_m" joint2="gripper_r_joint" polycoef="0 1 0 0 0" solref="0.008 1" solimp="0.99 0.999 0.001"/>
  </equality>

  <!-- Position servos, one per arm joint and one per gripper, named like their joints. Gains, force limits,
       damping and armature are ESTIMATES tuned for a stable stand-still at timestep 0.002 (tests/geometry). -->
  <actuator>
    <position name="yumi_joint_1_l" joint="yumi_joint_1_l" kp="2000" ctrlrange="-2.94088 2.94088" forcerange="-30 30"/>
    <position name="yumi_joint_2_l" joint="yumi_joint_2_l" kp="2000" ctrlrange="-2.504547 0.759218" forcerange="-30 30"/>
    <position name="yumi_joint_7_l" joint="yumi_joint_7_l" kp="1000" ctrlrange="-2.94088 2.94088" forcerange="-20 20"/>
    <position name="yumi_joint_3_l" joint="yumi_joint_3_l" kp="1000" ctrlrange="-2.155482 1.396263" forcerange="-20 20"/>
    <position name="yumi_joint_4_l" joint="yumi_joint_4_l" kp="500" ctrlrange="-5.061455 5.061455" forcerange="-10 10"/>
    <position name="yumi_joint_5_l" joint="yumi_joint_5_l" kp="300" ctrlrange="-1.53589 2.408554" forcerange="-6 6"/>
    <position name="yumi_joint_6_l" joint="yumi_joint_6_l" kp="200" ctrlrange="-3.996804 3.996804" forcerange="-4 4"/>
    <position name="gripper_l_joint" joint="gripper_l_joint" kp="5000" ctrlrange="0 0.025" forcerange="-20 20"/>
    <position name="yumi_joint_1_r" joint="yumi_joint_1_r" kp="2000" ctrlrange="-2.94088 2.94088" forcerange="-30 30"/>
    <position name="yumi_joint_2_r" joint="yumi_joint_2_r" kp="2000" ctrlrange="-2.504547 0.759218" forcerange="-30 30"/>
    <position name="yumi_joint_7_r" joint="yumi_joint_7_r" kp="1000" ctrlrange="-2.94088 2.94088" forcerange="-20 20"/>
    <position name="yumi_joint_3_r" joint="yumi_joint_3_r" kp="1000" ctrlrange="-2.155482 1.396263" forcerange="-20 20"/>
    <position name="yumi_joint_4_r" joint="yumi_joint_4_r" kp="500" ctrlrange="-5.061455 5.061455" forcerange="-10 10"/>
    <position name="yumi_joint_5_r" joint="yumi_joint_5_r" kp="300" ctrlrange="-1.53589 2.408554" forcerange="-6 6"/>
    <position name="yumi_joint_6_r" joint="yumi_joint_6_r" kp="200" ctrlrange="-3.996804 3.996804" forcerange="-4 4"/>
    <position name="gripper_r_joint" joint="gripper_r_joint" kp="5000" ctrlrange="0 0.025" forcerange="-20 20"/>
  </actuator>

  <!-- home: both arms raised in front, grippers pointing down, open (geometry/yumi_constants.h kHome*).
       qpos order = joint order: left arm (chain order), left fingers, right arm, right fingers; ctrl has one
       value per gripper. A scene that adds
       free-joint objects must append their 7 qpos values here (or drop this keyframe). -->
  <keyframe>
    <key name="home" qpos="-0.4097 -0.7202 0.8294 0.8249 -1.4927 -0.7577 -1.0216 0.02 0.02 0.4075 -0.7209 -0.8301 0.8248 1.492 -0.7591 1.0218 0.02 0.02" ctrl="-0.4097 -0.7202 0.8294 0.8249 -1.4927 -0.7577 -1.0216 0.02 0.4075 -0.7209 -0.8301 0.8248 1.492 -0.7591 1.0218 0.02"/>
  </keyframe>
</mujoco>
