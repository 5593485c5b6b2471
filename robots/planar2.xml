<!--
  Two-link planar arm, the same arm as robosmc::PlanarArm with lengths (1.0, 0.8) m and masses
  (2.0, 1.5) kg: uniform rods (COM at mid-link, I_zz = m l^2 / 12 about the COM), hinge axes along
  +z, the arm moving in the vertical x-y plane with gravity 9.81 m/s^2 along -y, joint angles from
  the +x axis, no damping, no armature, no joint or torque limits. The tiny I_xx only keeps the
  inertia physical; it never enters the planar dynamics. Site "ee" is the tip of link 2.
-->
<mujoco model="planar2">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="RK4" gravity="0 -9.81 0"/>

  <default>
    <joint type="hinge" axis="0 0 1" damping="0" armature="0" limited="false"/>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1"/>
  </default>

  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="joint1"/>
      <!-- m = 2.0 kg, l = 1.0 m: I_zz = 2.0 * 1.0^2 / 12 -->
      <inertial mass="2.0" pos="0.5 0 0" diaginertia="1e-6 0.1666666666666667 0.1666666666666667"/>
      <geom fromto="0 0 0 1.0 0 0"/>
      <body name="link2" pos="1.0 0 0">
        <joint name="joint2"/>
        <!-- m = 1.5 kg, l = 0.8 m: I_zz = 1.5 * 0.8^2 / 12 = 0.08 -->
        <inertial mass="1.5" pos="0.4 0 0" diaginertia="1e-6 0.08 0.08"/>
        <geom fromto="0 0 0 0.8 0 0"/>
        <site name="ee" pos="0.8 0 0" size="0.01"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="tau1" joint="joint1"/>
    <motor name="tau2" joint="joint2"/>
  </actuator>
</mujoco>
