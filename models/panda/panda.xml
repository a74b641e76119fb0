<!--
  Franka Emika Panda with the Franka hand, for MuJoCo 2.2.

  Kinematics: the manufacturer's modified (Craig) DH table, exactly as models/panda.urdf. Row i
  (a_{i-1}, d_i, alpha_{i-1}) puts body i at RotX(alpha) TransX(a) TransZ(d) of its parent, i.e.
  pos = (a, -sin(alpha) d, cos(alpha) d), quat = RotX(alpha); every joint turns about its own z.
  The hand sits on the flange (0.107 m along link 7's z) turned -pi/4 about z; the site
  panda_hand_tcp is the fingertip centre, 0.1034 m along the hand's z.

  Inertia: link masses 1-7 as identified by Gaz et al. (2019); centres of mass and inertias are
  those of models/panda.urdf (solid primitives, not identified values). Hand 0.70 kg plus
  0.015 kg per finger (0.73 kg in all).

  Joint limits, torque limits (motor ctrlrange 87/12 N m) from the data sheet. Damping and
  armature are modelling choices, not identified values:
    damping 0.5 N m s/rad (joints 1-4), 0.2 (5-7): a little viscous loss like the real joints,
      integrated implicitly by the Euler integrator;
    armature 0.10 kg m^2 (1-4), 0.03 (5-7): about the reflected rotor inertia of harmonic-drive
      joints; it also keeps the light wrist joints stable at the 1 ms step.
  Geometry: only the hand and the fingers collide (class panda_contact: contype 1, matched by the
  person's arm); the links are visual and inertial only.
  Gravity: the robot compensates its own gravity in torque control; MuJoCo 2.2 has no gravcomp,
  so the simulation backend adds the gravity torques of this subtree every step.
-->
<mujoco model="panda">
  <compiler angle="radian" inertiafromgeom="false"/>
  <default>
    <default class="panda">
      <joint limited="true" damping="0.5" armature="0.1"/>
      <geom contype="0" conaffinity="0" group="1" rgba="0.92 0.92 0.95 1"/>
      <default class="panda_wrist">
        <joint damping="0.2" armature="0.03"/>
      </default>
      <default class="panda_contact">
        <geom contype="1" conaffinity="0" group="1" condim="3" friction="0.5 0.005 0.0001"/>
      </default>
      <default class="panda_finger">
        <joint type="slide" limited="true" range="0 0.04" damping="5" armature="0.01"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="panda_link0" childclass="panda">
      <geom type="cylinder" size="0.08 0.1" pos="0 0 0.1" rgba="0.25 0.25 0.28 1"/>
      <body name="panda_link1" pos="0 0 0.333">
        <inertial pos="0 0 -0.1" mass="4.970684" diaginertia="0.0210426 0.0210426 0.00894723"/>
        <joint name="panda_joint1" axis="0 0 1" range="-2.8973 2.8973"/>
        <geom type="cylinder" size="0.06 0.1" pos="0 0 -0.1"/>
        <body name="panda_link2" quat="0.7071067811865476 -0.7071067811865476 0 0">
          <inertial pos="0 -0.08 0" mass="0.646926" diaginertia="0.00196234 0.00116447 0.00196234"/>
          <joint name="panda_joint2" axis="0 0 1" range="-1.7628 1.7628"/>
          <geom type="cylinder" size="0.06 0.08" pos="0 -0.08 0" quat="0.7071067811865476 0.7071067811865476 0 0"/>
          <geom type="sphere" size="0.06"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.7071067811865476 0.7071067811865476 0 0">
            <inertial pos="0.04 0 -0.08" mass="3.228604" diaginertia="0.00979343 0.00979343 0.00581149"/>
            <joint name="panda_joint3" axis="0 0 1" range="-2.8973 2.8973"/>
            <geom type="cylinder" size="0.06 0.08" pos="0.04 0 -0.08"/>
            <body name="panda_link4" pos="0.0825 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
              <inertial pos="-0.04 0.08 0" mass="3.587895" diaginertia="0.0108833 0.00645821 0.0108833"/>
              <joint name="panda_joint4" axis="0 0 1" range="-3.0718 -0.0698"/>
              <geom type="cylinder" size="0.06 0.08" pos="-0.04 0.08 0" quat="0.7071067811865476 0.7071067811865476 0 0"/>
              <geom type="sphere" size="0.06"/>
              <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
                <inertial pos="0 0 -0.12" mass="1.225946" diaginertia="0.00665076 0.00665076 0.00153243"/>
                <joint name="panda_joint5" class="panda_wrist" axis="0 0 1" range="-2.8973 2.8973"/>
                <geom type="cylinder" size="0.05 0.12" pos="0 0 -0.12"/>
                <body name="panda_link6" quat="0.7071067811865476 0.7071067811865476 0 0">
                  <inertial pos="0.044 0 0" mass="1.666555" diaginertia="0.00208319 0.00304146 0.00304146"/>
                  <joint name="panda_joint6" class="panda_wrist" axis="0 0 1" range="-0.0175 3.7525"/>
                  <geom type="cylinder" size="0.05 0.06" pos="0.044 0 0" quat="0.7071067811865476 0 0.7071067811865476 0"/>
                  <body name="panda_link7" pos="0.088 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
                    <inertial pos="0 0 0.05" mass="0.735522" diaginertia="0.00134233 0.00134233 0.000919402"/>
                    <joint name="panda_joint7" class="panda_wrist" axis="0 0 1" range="-2.8973 2.8973"/>
                    <geom type="cylinder" size="0.05 0.06" pos="0 0 0.05"/>
                    <site name="panda_flange" pos="0 0 0.107" size="0.005"/>
                    <body name="panda_hand" pos="0 0 0.107" quat="0.9238795325112867 0 0 -0.3826834323650898">
                      <inertial pos="0 0 0.035" mass="0.7" diaginertia="0.00261917 0.000495833 0.00254333"/>
                      <geom class="panda_contact" type="box" size="0.03 0.1 0.035" pos="0 0 0.035"/>
                      <site name="panda_hand_tcp" pos="0 0 0.1034" size="0.006" rgba="1 0.2 0.2 1"/>
                      <body name="panda_leftfinger" pos="0 0 0.0584">
                        <inertial pos="0 0 0.0225" mass="0.015" diaginertia="3.03125e-06 3.03125e-06 1e-06"/>
                        <joint name="panda_finger_joint1" class="panda_finger" axis="0 1 0"/>
                        <geom class="panda_contact" type="box" size="0.01 0.01 0.0225" pos="0 0.01 0.0225" rgba="0.3 0.3 0.32 1"/>
                      </body>
                      <body name="panda_rightfinger" pos="0 0 0.0584">
                        <inertial pos="0 0 0.0225" mass="0.015" diaginertia="3.03125e-06 3.03125e-06 1e-06"/>
                        <joint name="panda_finger_joint2" class="panda_finger" axis="0 -1 0"/>
                        <geom class="panda_contact" type="box" size="0.01 0.01 0.0225" pos="0 -0.01 0.0225" rgba="0.3 0.3 0.32 1"/>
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
  </worldbody>

  <contact>
    <exclude body1="panda_hand" body2="panda_leftfinger"/>
    <exclude body1="panda_hand" body2="panda_rightfinger"/>
    <exclude body1="panda_leftfinger" body2="panda_rightfinger"/>
  </contact>

  <equality>
    <!-- the two fingers move together, like the Franka hand's mechanical coupling -->
    <joint name="panda_finger_coupling" joint1="panda_finger_joint1" joint2="panda_finger_joint2" polycoef="0 1 0 0 0"/>
  </equality>

  <actuator>
    <motor name="panda_motor1" joint="panda_joint1" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_motor2" joint="panda_joint2" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_motor3" joint="panda_joint3" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_motor4" joint="panda_joint4" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_motor5" joint="panda_joint5" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="panda_motor6" joint="panda_joint6" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="panda_motor7" joint="panda_joint7" ctrllimited="true" ctrlrange="-12 12"/>
    <!-- finger opening per finger [m]; 0.04 is fully open -->
    <position name="panda_gripper" joint="panda_finger_joint1" kp="200" ctrllimited="true" ctrlrange="0 0.04"/>
  </actuator>
</mujoco>
