# explorer_sim/SimulatorNodelet (keys = explorer_sim::SimulatorParams). The robot's size and limits
# come from the robot profile (turtlebot2_kobuki.yaml), loaded into the same namespace.
world: ""                    # map_server YAML of the world: set by the launch file
unknown_is_obstacle: true    # unknown cells are solid (closes a real building's SLAM map)
outside_is_obstacle: true    # beyond the image is a wall to the robot AND the lidar (beams return the
                             # image border's range, as Stage's floorplan boundary); false: free space
                             # to both (the robot may drive off the image, beams leaving it return nothing)
start_x: 0.0                 # [m] world frame; set per world by the launch file
start_y: 0.0
start_yaw: 0.0               # [rad]
contact_release_distance: 0.01  # [m] gap that ends a contact episode

physics_rate: 100.0          # [Hz] of sim time
scan_rate: 10.0              # [Hz]
odom_rate: 50.0              # [Hz] odom, base_pose_ground_truth, tf odom->base_footprint (Kobuki: 50)
clock_rate: 100.0            # [Hz] /clock (0: every physics step)
speed_factor: 1.0            # sim s per wall s; 0 = as fast as possible
cmd_vel_timeout: 0.5         # [s] of sim time without cmd_vel -> stop

cmd_vel_topic: cmd_vel
odom_topic: odom
scan_topic: scan
ground_truth_topic: base_pose_ground_truth
world_frame: map
odom_frame: odom
base_frame: base_footprint
base_link_frame: base_link
laser_frame: laser
base_link_z: 0.0102          # [m] base_link above base_footprint (Kobuki)
publish_tf: true
publish_static_tf: true      # base_footprint->base_link->laser; the launch files turn it off and run
                             # robot_state_publisher with the URDF (same poses) instead
odom_origin: world           # world: odom == world at start; start: odom starts at zero

# Lidar: a 360-degree RPLidar-class scanner on the top plate (pose relative to base_link).
laser_beams: 360
laser_fov_deg: 360.0
laser_range_min: 0.15        # [m]
laser_range_max: 12.0        # [m]
laser_noise_stddev: 0.01     # [m]
laser_no_return_as_range_max: false  # false: +inf without return (REP-117)
laser_x: 0.0
laser_y: 0.0
laser_z: 0.30
laser_yaw: 0.0

# Odometry error model: perfect by default, so odom == ground truth.
odom_linear_noise: 0.0       # [m/sqrt(m)]
odom_angular_noise: 0.0      # [rad/sqrt(rad)]
odom_linear_scale_error: 0.0 # relative
odom_yaw_drift: 0.0          # [rad/m]
seed: 1
parallel_scan: true          # ray casting in a second thread, pipelined with the physics steps

# Fault injection for robustness tests (sim time; start < 0: never): the sensor falls silent for
# the duration, as a stalled driver would; the robot itself keeps moving.
lidar_outage_start: -1.0     # [s]
lidar_outage_duration: 0.0   # [s]
odom_outage_start: -1.0      # [s]
odom_outage_duration: 0.0    # [s]
# Frozen odometry: from start [s after the first command that moves the robot], for duration,
# /odom and the odom tf repeat the pose they had (fresh stamps, zero twist) while the robot moves;
# then they integrate on from there.
odom_freeze_start: -1.0      # [s]
odom_freeze_duration: 0.0    # [s]
