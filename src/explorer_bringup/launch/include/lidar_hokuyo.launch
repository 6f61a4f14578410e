<!-- Hokuyo URG/UTM/UST through urg_node (publishes sensor_msgs/LaserScan on scan).
     Included by explore_robot.launch with lidar:=hokuyo. -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="port" default="" doc="serial device; empty: serial_port of lidar_hokuyo.yaml"/>
  <arg name="frame" default="laser"/>
  <arg name="scan_topic" default="scan"/>

  <node pkg="urg_node" type="urg_node" name="lidar" output="screen" respawn="true" respawn_delay="2">
    <rosparam command="load" file="$(arg config_dir)/lidar_hokuyo.yaml"/>
    <param if="$(eval port != '')" name="serial_port" value="$(arg port)"/>
    <param name="frame_id" value="$(arg frame)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
  </node>
</launch>
