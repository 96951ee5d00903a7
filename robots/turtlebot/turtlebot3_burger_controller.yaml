# Closed-loop primitive controller for the TurtleBot3 Burger (robots/turtlebot/turtlebot3_burger.urdf).
# Every key is required; unknown keys are errors.

drive:
  left_wheel_joint: wheel_left_joint
  right_wheel_joint: wheel_right_joint
  # Odometry geometry (ROBOTIS turtlebot3_bringup/param/burger.yaml: wheels.radius / separation).
  # Checked against the URDF when the body loads.
  wheel_radius_m: 0.033
  wheel_separation_m: 0.160

limits:
  # TurtleBot3 e-Manual "Specifications": max 0.22 m/s, 2.84 rad/s.
  max_linear_velocity_mps: 0.22
  max_angular_velocity_radps: 2.84
  # Acceleration limits of the ROBOTIS Nav2 parameters for the Burger (acc_lim_x 2.5,
  # acc_lim_theta 3.2).
  max_linear_acceleration_mps2: 2.5
  max_angular_acceleration_radps2: 3.2
  # Dynamixel XL430-W250 stall torque at 11.1 V is 1.4 N*m; the motor limit per wheel.
  max_wheel_torque_nm: 1.4

gains:
  linear_per_s: 4.0       # commanded speed = gain * remaining distance (then limited)
  heading_per_s: 8.0      # turn rate = gain * heading error (then limited)
  bearing_per_s: 5.0      # while driving: turn rate = gain * bearing error to the target
  max_drive_bearing_rad: 0.5  # turn in place first when the target's bearing is off by more

tolerances:
  position_m: 0.020       # a primitive ends within this of the target cell centre ...
  heading_rad: 0.050      # ... and this of the target cardinal heading (2.9 degrees)
  settled_linear_mps: 0.01
  settled_angular_radps: 0.05
  # Discretisation: a heading within this of a cardinal direction counts as facing it.
  cardinal_rad: 0.314     # 18 degrees

contact:
  # Coulomb friction of the wheels and of the rest of the robot (chassis and caster ball: a
  # caster with friction drags); the floor is 1.0.
  wheel_friction: 1.0
  chassis_friction: 0.0
  floor_friction: 1.0
  # A block pressed against a wall or another block for this long while being pushed is jammed.
  jam_time_s: 0.4
