# rplidar_ros/rplidarNode (Slamtec RPLidar A1/A2/A3/S1...), loaded by launch/include/lidar_rplidar.launch.
# explore_robot.launch's lidar_port and lidar_frame args override serial_port and frame_id.
serial_port: /dev/rplidar         # udev link (README "Real TurtleBot"); /dev/ttyUSB0 without the rule
serial_baudrate: 115200           # A1, A2M8; 256000 for A2M12, A3, S1
frame_id: laser                   # the URDF's laser link
inverted: false                   # true when mounted upside down
angle_compensate: true            # one range per fixed angle step
scan_mode: ""                     # empty: the lidar's default (Standard / Sensitivity / Stability)
