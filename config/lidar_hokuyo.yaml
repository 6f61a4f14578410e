# urg_node/urg_node (Hokuyo URG-04LX, UTM-30LX, UST series), loaded by launch/include/lidar_hokuyo.launch.
# explore_robot.launch's lidar_port and lidar_frame args override serial_port and frame_id.
serial_port: /dev/hokuyo          # udev link (README "Real TurtleBot"); /dev/ttyACM0 without the rule
serial_baud: 115200
ip_address: ""                    # set for an Ethernet model (UST-10LX: 192.168.0.10); then serial_port is unused
frame_id: laser                   # the URDF's laser link
calibrate_time: true              # estimate the lidar's clock offset at start (stamps closer to the truth)
publish_intensity: false
publish_multiecho: false
angle_min: -2.0943951             # [rad] -120 deg: the URG-04LX's field of view
angle_max: 2.0943951              # [rad] +120 deg
