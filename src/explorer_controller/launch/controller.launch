<launch>
  <!-- The controller alone: `roslaunch explorer_controller controller.launch [manager:=NAME]`.
       Follows `path`:=$(arg path), publishes cmd_vel; config from the workspace root. -->
  <arg name="root" default="$(dirname)/../../.."/>
  <arg name="manager" default=""/>  <!-- empty: standalone -->
  <arg name="path" default="/planner/path"/>
  <arg name="use_map" default="false"/>
  <node pkg="nodelet" type="nodelet" name="controller" output="screen"
        args="$(eval 'standalone explorer_controller/ControllerNodelet' if manager == '' else 'load explorer_controller/ControllerNodelet ' + manager)">
    <rosparam command="load" file="$(arg root)/config/turtlebot2_kobuki.yaml"/>
    <rosparam command="load" file="$(arg root)/config/controller.yaml"/>
    <param name="use_map" value="$(arg use_map)"/>
    <remap from="path" to="$(arg path)"/>
  </node>
</launch>
