<!--
  The lecture's 3-DOF RRR manipulator ("사례 연구: 3-DOF RRR 매니퓰레이터 모델링").

  Modified (Craig) DH table, as the lecture prints it, with l = 0.4 m:

      i   alpha_{i-1}   a_{i-1}   d_i   theta_i
      1   0             0         0     q1
      2   -pi/2         0         0     q2
      3   0             l         0     q3

  Each body's frame IS the DH frame B_i. A body's pos/quat give its pose in its parent, i.e.
  the fixed part of the link transform, Rot_x(alpha_{i-1}) Trans_x(a_{i-1}); its hinge turns
  about the body's own z axis, which is Rot_z(theta_i) (d_i = 0 here). So

      {}^{i-1}D_i = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(q_i) Trans_z(d_i).

  Sites B0..B3 mark the DH frames, and P the tool point at ^3r_3P = (l3, 0, 0), l3 = 0.3 m
  (notebooks/errata.md#e9: B_3 sits on joint 3's axis, so only P shows q3). lab.robots.rrr() is the same
  robot as a DH chain, and `python -m lab compare` checks the two frame by frame.

  Look at it:  python -m mujoco.viewer --mjcf=models/rrr.xml
-->
<mujoco model="rrr">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 0"/>

  <visual>
    <global offwidth="800" offheight="600"/>
  </visual>

  <default>
    <joint type="hinge" axis="0 0 1" damping="0.1"/>
    <site type="sphere" size="0.015" rgba="1 0.6 0 1"/>
    <geom contype="0" conaffinity="0" density="500"/>
    <default class="joint_cylinder">
      <geom type="cylinder" size="0.035 0.05" rgba="0.3 0.3 0.35 1"/>
    </default>
    <default class="link">
      <geom type="capsule" size="0.025" rgba="0.2 0.5 0.8 1"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.9 0.9 0.9" rgb2="0.75 0.75 0.75"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>

  <worldbody>
    <light pos="0.5 -0.5 1.5" dir="-0.3 0.3 -1"/>
    <geom name="floor" type="plane" pos="0 0 -0.5" size="1 1 0.01" material="grid"/>
    <!-- A pedestal below B_0, so that the arm can reach below its shoulder. -->
    <geom name="pedestal" type="cylinder" fromto="0 0 -0.5 0 0 -0.06" size="0.06"
          rgba="0.5 0.5 0.5 1"/>

    <!-- B_0: the base frame, the world frame here. It coincides with B_1 at q1 = 0. -->
    <site name="B0" pos="0 0 0"/>

    <!-- Row 1: alpha_0 = 0, a_0 = 0, d_1 = 0, theta_1 = q1. Joint 1 turns about z_1 (vertical). -->
    <body name="link1" pos="0 0 0">
      <joint name="q1"/>
      <site name="B1" pos="0 0 0"/>
      <geom class="joint_cylinder" name="joint1"/>

      <!-- Row 2: alpha_1 = -pi/2 (a quarter turn about x_1), a_1 = 0, d_2 = 0, theta_2 = q2.
           quat = (cos(alpha/2), sin(alpha/2), 0, 0) with alpha = -pi/2. -->
      <body name="link2" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
        <joint name="q2"/>
        <site name="B2" pos="0 0 0"/>
        <geom class="joint_cylinder" name="joint2" size="0.03 0.045"/>
        <!-- The link of length l along x_2 towards joint 3. -->
        <geom class="link" name="link2_geom" fromto="0 0 0 0.4 0 0"/>

        <!-- Row 3: alpha_2 = 0, a_2 = l = 0.4 along x_2, d_3 = 0, theta_3 = q3. -->
        <body name="link3" pos="0.4 0 0">
          <joint name="q3"/>
          <site name="B3" pos="0 0 0"/>
          <geom class="joint_cylinder" name="joint3" size="0.03 0.04"/>
          <!-- The tool link to P, l3 = 0.3 along x_3. -->
          <geom class="link" name="link3_geom" fromto="0 0 0 0.3 0 0" rgba="0.85 0.35 0.2 1"/>
          <site name="P" pos="0.3 0 0" rgba="1 0 0 1" size="0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
