<launch>
  <!-- The simulator alone: `roslaunch explorer_sim simulator.launch world:=/path/world.yaml`.
       Config files live at the workspace root (config/, maps/). -->
  <arg name="root" default="$(dirname)/../../.."/>
  <arg name="world" default="$(arg root)/maps/office.yaml"/>
  <arg name="start_x" default="1.5"/>
  <arg name="start_y" default="8.0"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="speed_factor" default="1.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="explorer_sim" type="simulator_node" name="sim" output="screen" required="true">
    <rosparam command="load" file="$(arg root)/config/turtlebot2_kobuki.yaml"/>
    <rosparam command="load" file="$(arg root)/config/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="speed_factor" value="$(arg speed_factor)"/>
  </node>
</launch>
