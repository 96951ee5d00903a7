<?xml version="1.0"?>
<!--
  TurtleBot3 Burger for the Strata Bullet body.

  Published numbers (ROBOTIS):
  - wheel radius 0.033 m, wheel separation 0.160 m (turtlebot3_bringup/param/burger.yaml,
    wheels.radius / wheels.separation); wheel width 0.018 m (turtlebot3_gazebo burger model.sdf)
  - footprint 138 x 178 x 192 mm (L x W x H) and total mass about 1 kg including SBC, battery
    and sensors (TurtleBot3 e-Manual, "Specifications")
  - link masses from turtlebot3_description/urdf/turtlebot3_burger.urdf: base_link 0.8257 kg,
    each wheel 0.0285 kg, LDS-01 lidar 0.114 kg; base collision box 0.140 m at x = -0.032 m;
    wheel axles 0.023 m above base_link, which is 0.010 m above the floor
  - max speed 0.22 m/s and 2.84 rad/s (e-Manual); those live in the controller YAML

  Written for Strata, not copied: the inertias are computed from the collision solids and the
  masses above (solid box / cylinder / sphere formulas), the inertial origins sit at the solids'
  centres, and the rear caster is a 6 mm sphere (the original is a small fixed box that drags).
  Sum of masses: 0.8257 + 0.114 + 2 * 0.0285 + 0.005 = 1.0017 kg.
-->
<robot name="turtlebot3_burger">

  <!-- The robot's reference frame: on the floor, midway between the wheels. -->
  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.010" rpy="0 0 0"/>
  </joint>

  <!-- Chassis: 0.140 m box. I = m/12 (b^2 + c^2) per axis. -->
  <link name="base_link">
    <inertial>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <mass value="0.8257"/>
      <inertia ixx="2.7557e-3" ixy="0" ixz="0" iyy="2.7557e-3" iyz="0" izz="2.6974e-3"/>
    </inertial>
    <collision>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <geometry>
        <box size="0.140 0.140 0.143"/>
      </geometry>
    </collision>
  </link>

  <!-- Wheels: cylinders r 0.033, width 0.018, axis along the joint's z (rolled to the robot's y).
       Ixx = Iyy = m (3 r^2 + h^2) / 12, Izz = m r^2 / 2. -->
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.080 0.023" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0285"/>
      <inertia ixx="8.5286e-6" ixy="0" ixz="0" iyy="8.5286e-6" iyz="0" izz="1.5518e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.033" length="0.018"/>
      </geometry>
    </collision>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.080 0.023" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0285"/>
      <inertia ixx="8.5286e-6" ixy="0" ixz="0" iyy="8.5286e-6" iyz="0" izz="1.5518e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.033" length="0.018"/>
      </geometry>
    </collision>
  </link>

  <!-- Rear caster ball, r 0.006, touching the floor: I = 2/5 m r^2. -->
  <joint name="caster_back_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_link"/>
    <origin xyz="-0.081 0 -0.004" rpy="0 0 0"/>
  </joint>

  <link name="caster_back_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="7.2e-8" ixy="0" ixz="0" iyy="7.2e-8" iyz="0" izz="7.2e-8"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.006"/>
      </geometry>
    </collision>
  </link>

  <!-- LDS-01 lidar on top: cylinder r 0.055, height 0.0315. -->
  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="-0.032 0 0.172" rpy="0 0 0"/>
  </joint>

  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.114"/>
      <inertia ixx="9.5636e-5" ixy="0" ixz="0" iyy="9.5636e-5" iyz="0" izz="1.7243e-4"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.055" length="0.0315"/>
      </geometry>
    </collision>
  </link>

</robot>
