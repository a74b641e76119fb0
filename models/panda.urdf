<?xml version="1.0"?>
<!--
  Franka Emika Panda arm with its hand, for rad's kinematics and for simulation.

  Kinematics: the manufacturer's modified (Craig) DH table. Row i (a_{i-1}, d_i, alpha_{i-1})
  becomes the origin of joint i as RotX(alpha) TransX(a) TransZ(d), i.e.
  xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0); the joint turns about its own z.
    joint  a [m]    d [m]   alpha [rad]
    1      0        0.333   0
    2      0        0       -pi/2
    3      0        0.316   pi/2
    4      0.0825   0       pi/2
    5      -0.0825  0.384   -pi/2
    6      0        0       pi/2
    7      0.088    0       pi/2
    flange 0        0.107   0
  At q = 0 the flange (panda_link8) sits at (0.088, 0, 0.926) m, pointing down. The hand is fixed
  at the flange turned -pi/4 about z; panda_hand_tcp is the fingertip centre, 0.1034 m along the
  hand's z.

  Limits: position, velocity and effort limits of the Panda's data sheet.
  Masses: links 1-7 as identified by Gaz et al. (2019); the hand's 0.73 kg is split into 0.70 kg
  for the body and 0.015 kg per finger. Centres of mass and inertias are NOT identified values:
  each link is a solid cylinder (the hand and fingers solid boxes) of the size in its visual
  element, placed on the segment between its joints. The base (panda_link0) is bolted down and
  the flange and TCP frames are massless, so they carry no inertial element.
  The visuals are those primitives; there is no collision geometry.
-->
<robot name="panda">
  <link name="panda_link0">
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
    </visual>
  </link>
  <link name="panda_link1">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.0210426" ixy="0" ixz="0" iyy="0.0210426" iyz="0" izz="0.00894723"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 -0.08 0" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.00196234" ixy="0" ixz="0" iyy="0.00116447" iyz="0" izz="0.00196234"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0.04 0 -0.08" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.00979343" ixy="0" ixz="0" iyy="0.00979343" iyz="0" izz="0.00581149"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="-0.04 0.08 0" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.0108833" ixy="0" ixz="0" iyy="0.00645821" iyz="0" izz="0.0108833"/>
    </inertial>
    <visual>
      <origin xyz="-0.04 0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.00665076" ixy="0" ixz="0" iyy="0.00665076" iyz="0" izz="0.00153243"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.24"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0.044 0 0" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.00208319" ixy="0" ixz="0" iyy="0.00304146" iyz="0" izz="0.00304146"/>
    </inertial>
    <visual>
      <origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.00134233" ixy="0" ixz="0" iyy="0.00134233" iyz="0" izz="0.000919402"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00261917" ixy="0" ixz="0" iyy="0.000495833" iyz="0" izz="0.00254333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.07"/></geometry>
    </visual>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand_tcp"/>
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <!-- Fingers: each slides 0 to 0.04 m; effort and velocity are nominal, the gripper is
       commanded through its own interface, not through these joints. -->
  <link name="panda_leftfinger">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.03125e-06" ixy="0" ixz="0" iyy="3.03125e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.045"/></geometry>
    </visual>
  </link>
  <link name="panda_rightfinger">
    <inertial>
      <!-- approximate, from solid primitives -->
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.03125e-06" ixy="0" ixz="0" iyy="3.03125e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.045"/></geometry>
    </visual>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.05" effort="70"/>
  </joint>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.05" effort="70"/>
    <mimic joint="panda_finger_joint1" multiplier="1" offset="0"/>
  </joint>
</robot>
