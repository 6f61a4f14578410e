# kobuki_node/KobukiNodelet (yujinrobot/kobuki, melodic branch; built on Noetic from .rosinstall),
# loaded by explore_robot.launch into the nodelet "mobile_base" of our manager. Keys as in the
# driver's own param/base.yaml; the values are ours.
device_port: /dev/kobuki          # udev link made by kobuki_ftdi's rules (explore_robot.launch: kobuki_port)

# Joint names of the wheels in /joint_states (our URDF: fixed joints of the same names).
wheel_left_joint_name: wheel_left_joint
wheel_right_joint_name: wheel_right_joint

# Battery voltages [V]: full charge, first warning (15 %), critical (5 %).
battery_capacity: 16.5
battery_low: 14.0
battery_dangerous: 13.2

cmd_vel_timeout: 0.6              # [s] the base stops when no command arrived for this long

# We are the only odometry source (no robot_pose_ekf): the driver publishes odom -> base_footprint,
# heading from its gyro.
publish_tf: true
use_imu_heading: true
odom_frame: odom                  # = odom_frame of turtlebot2_kobuki.yaml
base_frame: base_footprint        # = base_frame of turtlebot2_kobuki.yaml
