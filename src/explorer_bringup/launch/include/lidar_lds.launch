<!-- TurtleBot3 LDS-01 (HLS-LFCD2) through hls_lfcd_lds_driver (hlds_laser_publisher publishes
     sensor_msgs/LaserScan on scan). Included by explore_robot.launch with lidar:=lds. -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="port" default="" doc="serial device; empty: port of lidar_lds.yaml"/>
  <arg name="frame" default="laser"/>
  <arg name="scan_topic" default="scan"/>

  <node pkg="hls_lfcd_lds_driver" type="hlds_laser_publisher" name="lidar" output="screen" respawn="true"
        respawn_delay="2">
    <rosparam command="load" file="$(arg config_dir)/lidar_lds.yaml"/>
    <param if="$(eval port != '')" name="port" value="$(arg port)"/>
    <param name="frame_id" value="$(arg frame)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
  </node>
</launch>
