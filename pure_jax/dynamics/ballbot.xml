<!--
  PURE riding ballbot with a seated rider (pure_jax.dynamics.MJCF_PATH).

  Frames: world x forward at yaw 0, z up. Robot frame: x forward, y left.
  Tree:   ball (free joint, rolls on the floor by friction)
            base (ball joint "tilt" at the ball centre: the frame, drivetrain and seat)
              rider_lower (welded to the seat: pelvis, thighs, legs, forearms)
              torso       (hinges torso_pitch (+ = lean forward), torso_roll (+ = lean left))
  Drive:  motor_pitch / motor_roll / motor_yaw act on the "tilt" ball joint, i.e. torques between
          the base and the ball about the base's own axes (a ball joint's actuator torque is
          expressed in the child (base) frame); the reaction spins the ball, which rolls.
  Rider:  rider_pitch / rider_roll are the rider's muscle torques between seat and torso.
          The torso hinges carry the trunk's visco-elastic stiffness/damping (nominal rider
          here; set per rider by pure_jax.dynamics.robot.rider_params).

  Per-rider model fields (changed per batch element by the backends, see robot.py):
    body_mass[rider_lower, torso], body_ipos[rider_lower, torso], body_inertia[rider_lower, torso],
    jnt_stiffness[torso_pitch, torso_roll], dof_damping[torso_pitch, torso_roll].
  The values below are the nominal rider (55 kg, 1.65 m).
-->
<mujoco model="pure_ballbot">
  <compiler angle="radian" autolimits="true"/>
  <!-- 1 ms physics: one control period (1/200 s) is exactly 5 physics steps. -->
  <option timestep="0.001" integrator="Euler" iterations="4" ls_iterations="8" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.65 1"/>
    <motor ctrllimited="false"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.1" contype="1" conaffinity="1" friction="1.0 0.03 0.0001"
          solref="0.005 1" rgba="0.8 0.8 0.8 1" group="0"/>
    <light pos="0 0 4" dir="0 0 -1"/>

    <body name="ball" pos="0 0 0.1143">
      <freejoint name="ball_free"/>
      <!-- rubber-coated hollow steel ball, 3 kg; I = 0.6 m r^2 (between a shell 2/3 and a solid 2/5) -->
      <inertial pos="0 0 0" mass="3.0" diaginertia="0.02352 0.02352 0.02352"/>
      <!-- condim 4: sliding plus torsional friction, so the yaw motor turns the body against the
           floor instead of spinning the ball (torsional coefficient 0.03 m: ~27 Nm at 92 kg, more
           than the 20 Nm yaw limit; the contact patch of a rubber-coated ball) -->
      <geom name="ball" type="sphere" size="0.1143" contype="1" conaffinity="1" condim="4"
            friction="1.0 0.03 0.0001" solref="0.005 1" rgba="0.2 0.2 0.25 1" group="0"/>

      <body name="base" pos="0 0 0">
        <joint name="tilt" type="ball"/>
        <!-- frame + drivetrain + batteries + seat: 34 kg (37 kg robot with the ball),
             COM 0.35 m above the floor (0.2357 m above the ball centre), box-like inertia -->
        <inertial pos="0 0 0.2357" mass="34.0" diaginertia="1.60 1.40 1.20"/>
        <geom name="drive" type="cylinder" pos="0 0 0.17" size="0.16 0.05"/>
        <geom name="column" type="box" pos="0 0 0.33" size="0.06 0.08 0.11"/>
        <geom name="seat" type="box" pos="0 0 0.4707" size="0.22 0.22 0.015" rgba="0.2 0.3 0.7 1"/>
        <!-- footprint of a seated person: 0.60 m wide, 0.50 m deep (visual only; obstacles push
             through ext_force) -->
        <geom name="footprint" type="box" pos="0 0 0.30" size="0.25 0.30 0.005" rgba="0.9 0.5 0.1 0.3"/>
        <site name="seat" pos="0 0 0.4857" size="0.01"/>
        <site name="imu" pos="0 0 0.30" size="0.01"/>

        <body name="rider_lower" pos="0 0 0.4857">
          <!-- pelvis, thighs, shanks and feet on the footrest, forearms on the thighs: 0.42 of the
               rider's mass, COM at seat level over the ball axis -->
          <inertial pos="0 0 0" mass="23.1" diaginertia="0.76097 0.76097 0.50941"/>
          <geom name="thighs" type="box" pos="0.12 0 0.06" size="0.20 0.16 0.06" rgba="0.3 0.5 0.3 1"/>
        </body>

        <body name="torso" pos="0 0 0.4857">
          <joint name="torso_pitch" type="hinge" axis="0 1 0" stiffness="258.17" damping="41.77"/>
          <joint name="torso_roll" type="hinge" axis="-1 0 0" stiffness="258.17" damping="41.77"/>
          <!-- head, arms and trunk: 0.58 of the rider's mass, COM 0.25 * height above the seat -->
          <inertial pos="0 0 0.4125" mass="31.9" diaginertia="1.46773 1.46773 0.36693"/>
          <geom name="trunk" type="capsule" fromto="0 0 0.08 0 0 0.55" size="0.14" rgba="0.3 0.5 0.3 1"/>
          <geom name="head" type="sphere" pos="0 0 0.72" size="0.10" rgba="0.9 0.75 0.6 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor_pitch" joint="tilt" gear="0 1 0 0 0 0"/>
    <motor name="motor_roll" joint="tilt" gear="-1 0 0 0 0 0"/>
    <motor name="motor_yaw" joint="tilt" gear="0 0 1 0 0 0"/>
    <motor name="rider_pitch" joint="torso_pitch" gear="1"/>
    <motor name="rider_roll" joint="torso_roll" gear="1"/>
  </actuator>
</mujoco>
