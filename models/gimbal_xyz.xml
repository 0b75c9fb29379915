<!--
  A gimbal for the lecture's Cardan (Tait-Bryan) X-Y-Z angles ("카르단 각", errata entry 5: notebooks/errata.md#e5).

  Three nested hinges turn the body K relative to the inertial frame I:
    1. alpha about I_x            (the outer ring, frame F1)
    2. beta  about the new y (1_y) (the middle ring, frame F2)
    3. gamma about K_z            (the body K)
  so the site K has  {}^I A_K = A_x(alpha) A_y(beta) A_z(gamma),  lab.rotations.matrix_from_cardan_xyz.

  At beta = +-pi/2 the outer and inner hinges turn about the same axis: gimbal lock. The
  angular Jacobian of site K (mj_jacSite) then has rank 2 instead of 3.

  qpos = (alpha, beta, gamma), radians.  Look at it:  python -m mujoco.viewer --mjcf=models/gimbal_xyz.xml
-->
<mujoco model="gimbal_xyz">
  <compiler angle="radian"/>
  <option gravity="0 0 0"/>
  <visual><global offwidth="800" offheight="600"/></visual>
  <default>
    <joint type="hinge" damping="0.05"/>
    <geom contype="0" conaffinity="0" density="200"/>
    <site type="sphere" size="0.012" rgba="1 0.6 0 1"/>
  </default>
  <worldbody>
    <light pos="0.4 -0.6 1.2" dir="-0.3 0.5 -1"/>
    <geom name="floor" type="plane" pos="0 0 -0.45" size="1 1 0.01" rgba="0.85 0.85 0.85 1"/>
    <geom name="stand" type="cylinder" fromto="0 0 -0.45 0 0 -0.36" size="0.02" rgba="0.4 0.4 0.4 1"/>
    <site name="I"/>
    <!-- Step 1: alpha about I_x. The outer ring lies in the plane normal to its hinge (x). -->
    <body name="outer">
      <joint name="alpha" axis="1 0 0"/>
      <geom name="outer_ring" type="cylinder" size="0.34 0.004" euler="0 1.5707963267948966 0" rgba="0.85 0.3 0.25 0.35"/>
      <geom name="outer_axis" type="capsule" fromto="-0.36 0 0 0.36 0 0" size="0.008" rgba="0.85 0.3 0.25 1"/>
      <site name="F1"/>
      <!-- Step 2: beta about the new y axis (the lecture's 1_y). -->
      <body name="middle">
        <joint name="beta" axis="0 1 0"/>
        <geom name="middle_ring" type="cylinder" size="0.26 0.004" euler="1.5707963267948966 0 0" rgba="0.25 0.6 0.3 0.35"/>
        <geom name="middle_axis" type="capsule" fromto="0 -0.3 0 0 0.3 0" size="0.008" rgba="0.25 0.6 0.3 1"/>
        <site name="F2"/>
        <!-- Step 3: gamma about K_z, the body's own z axis. -->
        <body name="body">
          <joint name="gamma" axis="0 0 1"/>
          <geom name="fuselage" type="box" size="0.12 0.04 0.02" rgba="0.2 0.4 0.85 1"/>
          <geom name="nose" type="capsule" fromto="0.12 0 0 0.2 0 0" size="0.015" rgba="0.9 0.8 0.2 1"/>
          <geom name="fin" type="box" pos="-0.1 0 0.04" size="0.02 0.005 0.03" rgba="0.2 0.4 0.85 1"/>
          <site name="K"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
