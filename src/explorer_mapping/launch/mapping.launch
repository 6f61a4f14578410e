<!-- The mapper alone, standalone or in an existing manager. Expects scan and tf (odom -> laser). -->
<launch>
  <arg name="manager" default="" doc="nodelet manager to load into; empty: standalone"/>
  <arg name="scan" default="scan"/>
  <arg name="robot_profile" default="$(dirname)/../../../config/turtlebot2_kobuki.yaml"/>
  <arg name="config" default="$(dirname)/../../../config/mapping.yaml"/>
  <node pkg="nodelet" type="nodelet" name="mapping"
        args="$(eval 'standalone explorer_mapping/MappingNodelet' if manager == '' else 'load explorer_mapping/MappingNodelet ' + manager)"
        output="screen">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
