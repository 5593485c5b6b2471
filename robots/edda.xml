<!--
  EDDA (Experimental Direct Drive Arm, TU Braunschweig), the arm of Galicki 2015, Section 4, with
  the STAND-IN parameters theta = (1.1030, 2.9362, 0.3658, 1.1712) of papers/NOTES.md section 2
  (the paper does not print theta). The same arm as robosmc::EddaModel; M and bias agree to 1e-9
  (tests/model/edda_test.cpp).

  Reasoning. For a planar two-link arm with link 1 of length l1, mass m_k, COM distance lc_k and
  I_k (zz, about the COM):
    theta1 = I1 + m1 lc1^2 + m2 l1^2 + theta3,   theta2 = m1 lc1 + m2 l1,
    theta3 = I2 + m2 lc2^2,                      theta4 = m2 lc2,
  and the paper's 0.3, 0.6 = l1, 2 l1 give l1 = 0.3 m. Only these four combinations enter the
  dynamics, so one more choice per link is free. NOTES.md's uniform rods (l2 = 0.4685 m,
  m2 = 5 kg, m1 = 1.915 m2) give theta = (1.10307, 2.93625, 0.36582, 1.17125): the stand-in
  rounded to 4 decimals. To match the rounded theta exactly we keep m2 = 5 kg and lc1 = l1/2 and
  solve the four equations for the rest:
    lc2 = theta4 / m2 = 0.23424 m,          I2 = theta3 - m2 lc2^2 = 0.091458112 kg m^2,
    m1 = (theta2 - m2 l1) / lc1 = 9.574666666666667 kg,
    I1 = theta1 - theta3 - m2 l1^2 - m1 lc1^2 = 0.07177 kg m^2
  (the uniform rods would have I2 = 0.0914551, I1 = 0.0718100: the "extra inertia" of the exact
  match is +3.0e-6 and -4.0e-5 kg m^2). Hinge axes along +z, the arm in the vertical x-y plane with
  gravity 9.81 m/s^2 along -y, q = 0 stretched along +x; no damping, armature, limits; the tiny
  I_xx only keeps the inertia physical. Site "ee" at the uniform-rod tip (l2 = 0.4685 m).
-->
<mujoco model="edda">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.0001" integrator="RK4" gravity="0 -9.81 0"/>

  <default>
    <joint type="hinge" axis="0 0 1" damping="0" armature="0" limited="false"/>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1"/>
  </default>

  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="joint1"/>
      <inertial mass="9.574666666666667" pos="0.15 0 0" diaginertia="1e-6 0.07177 0.07177"/>
      <geom fromto="0 0 0 0.3 0 0"/>
      <body name="link2" pos="0.3 0 0">
        <joint name="joint2"/>
        <inertial mass="5.0" pos="0.23424 0 0" diaginertia="1e-6 0.091458112 0.091458112"/>
        <geom fromto="0 0 0 0.4685 0 0"/>
        <site name="ee" pos="0.4685 0 0" size="0.01"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="tau1" joint="joint1"/>
    <motor name="tau2" joint="joint2"/>
  </actuator>
</mujoco>
