<!-- A two-arm toy robot for the executor's unit tests: three hinge joints and two fingers per arm, position
     actuators, a weld per hand for one free box. Not the YuMi: it only has to be small and predictable. -->
<mujoco model="toy_arms">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.002" cone="elliptic" impratio="10"/>
  <default>
    <joint damping="2" armature="0.01"/>
    <position kp="300"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.8 0.8 0.8 1"/>
    <body name="left_base" pos="0 0.4 0.5">
      <joint name="l1" type="hinge" axis="0 0 1" range="-3 3"/>
      <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.03" mass="1"/>
      <body name="left_link2" pos="0.2 0 0">
        <joint name="l2" type="hinge" axis="0 1 0" range="-3 3"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.025" mass="0.5"/>
        <body name="left_hand" pos="0.2 0 0">
          <joint name="l3" type="hinge" axis="1 0 0" range="-3 3"/>
          <geom type="box" size="0.02 0.04 0.02" mass="0.2"/>
          <site name="tcp_left" pos="0.06 0 0"/>
          <body name="left_finger_a" pos="0.05 0.02 0">
            <joint name="lf1" type="slide" axis="0 1 0" range="0 0.03"/>
            <geom type="box" size="0.01 0.004 0.01" mass="0.02"/>
          </body>
          <body name="left_finger_b" pos="0.05 -0.02 0">
            <joint name="lf2" type="slide" axis="0 -1 0" range="0 0.03"/>
            <geom type="box" size="0.01 0.004 0.01" mass="0.02"/>
          </body>
        </body>
      </body>
    </body>
    <body name="right_base" pos="0 -0.4 0.5">
      <joint name="r1" type="hinge" axis="0 0 1" range="-3 3"/>
      <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.03" mass="1"/>
      <body name="right_link2" pos="0.2 0 0">
        <joint name="r2" type="hinge" axis="0 1 0" range="-3 3"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.025" mass="0.5"/>
        <body name="right_hand" pos="0.2 0 0">
          <joint name="r3" type="hinge" axis="1 0 0" range="-3 3"/>
          <geom type="box" size="0.02 0.04 0.02" mass="0.2"/>
          <site name="tcp_right" pos="0.06 0 0"/>
          <body name="right_finger_a" pos="0.05 0.02 0">
            <joint name="rf1" type="slide" axis="0 1 0" range="0 0.03"/>
            <geom type="box" size="0.01 0.004 0.01" mass="0.02"/>
          </body>
          <body name="right_finger_b" pos="0.05 -0.02 0">
            <joint name="rf2" type="slide" axis="0 -1 0" range="0 0.03"/>
            <geom type="box" size="0.01 0.004 0.01" mass="0.02"/>
          </body>
        </body>
      </body>
    </body>
    <body name="box" pos="0.6 0 0.03">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.03 0.03 0.03" mass="0.1" rgba="0.9 0.2 0.2 1"/>
    </body>
  </worldbody>
  <equality>
    <weld name="grasp_left_box" body1="left_hand" body2="box" active="false"/>
    <weld name="grasp_right_box" body1="right_hand" body2="box" active="false"/>
  </equality>
  <actuator>
    <position name="l1" joint="l1"/>
    <position name="l2" joint="l2"/>
    <position name="l3" joint="l3"/>
    <position name="lf1" joint="lf1" ctrlrange="0 0.03" forcerange="-20 20"/>
    <position name="lf2" joint="lf2" ctrlrange="0 0.03" forcerange="-20 20"/>
    <position name="r1" joint="r1"/>
    <position name="r2" joint="r2"/>
    <position name="r3" joint="r3"/>
    <position name="rf1" joint="rf1" ctrlrange="0 0.03" forcerange="-20 20"/>
    <position name="rf2" joint="rf2" ctrlrange="0 0.03" forcerange="-20 20"/>
  </actuator>
</mujoco>
