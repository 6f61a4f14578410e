# Robot profile: Kobuki TurtleBot 2 with a 360-degree 2D lidar (RPLidar A2 class) on its top plate.
# Loaded into the private namespace of every nodelet that needs the robot's size or limits.
robot_radius: 0.177          # [m] Kobuki base
max_linear_velocity: 0.5     # [m/s] Kobuki hardware limit is 0.7; lower speeds map better (paper, Sec. V)
max_angular_velocity: 2.0    # [rad/s] hardware limit about 3.14
max_linear_acceleration: 1.0 # [m/s^2] turtlebot velocity smoother default
max_angular_acceleration: 3.0 # [rad/s^2]
# Frames (REP-105). Rename here for another robot.
map_frame: map
odom_frame: odom
base_frame: base_footprint
