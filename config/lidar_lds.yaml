# hls_lfcd_lds_driver/hlds_laser_publisher (TurtleBot3 LDS-01, HLS-LFCD2), loaded by
# launch/include/lidar_lds.launch. explore_robot.launch's lidar_port and lidar_frame args override
# port and frame_id.
port: /dev/lds                    # udev link (README "Real TurtleBot"); /dev/ttyUSB0 without the rule
frame_id: laser                   # the URDF's laser link (TurtleBot3's own URDF calls it base_scan)
