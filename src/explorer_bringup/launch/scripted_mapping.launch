<!-- Scripted mapping (the demo until exploration lands): the simulator and the mapper in one
     nodelet manager, and a waypoint driver along a route; the map is saved through
     /mapping/save_map by the caller (scripts/demo). -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="world" default="$(find explorer_bringup)/maps/office.yaml"/>
  <arg name="route" default="$(find explorer_bringup)/maps/office_route.yaml"/>
  <arg name="x" default="1.5"/>
  <arg name="y" default="8.0"/>
  <arg name="yaw" default="0.0"/>
  <arg name="speed" default="10.0" doc="sim seconds per wall second (0: as fast as possible)"/>
  <arg name="results_dir" default="/tmp/explorer_results"/>
  <arg name="rviz" default="false"/>
  <arg name="odom_noise" default="" doc="a YAML of odometry error loaded over sim.yaml, e.g. config/sim_odom_kobuki.yaml; empty: perfect odometry"/>
  <arg name="scan_matching" default="" doc="true | false overrides mapping.yaml's scan_matching; empty: mapping.yaml's (true) with odom_noise, false with perfect odometry"/>
  <arg name="scan_matching_used" value="$(eval scan_matching if scan_matching != '' else ('' if odom_noise != '' else 'false'))"/>
  <arg name="drive_speed" default="" doc="[m/s] the driver's top speed, and the simulator's limit (the robot profile's 0.5 m/s is a software limit; the Kobuki's hardware limit is 0.7); empty: their defaults"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find explorer_bringup)/urdf/turtlebot2.urdf"/>
  <!-- The robot model's frames (base_footprint -> base_link -> laser) from their own process, as on
       the real robot; the simulator's static tf is off (its laser pose in sim.yaml is the same). -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>

  <node pkg="nodelet" type="nodelet" name="sim" args="load explorer_sim/SimulatorNodelet manager" output="screen"
        required="true">
    <rosparam command="load" file="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg x)"/>
    <param name="start_y" value="$(arg y)"/>
    <param name="start_yaw" value="$(arg yaw)"/>
    <param name="speed_factor" value="$(arg speed)"/>
    <param name="publish_static_tf" value="false"/>
    <rosparam if="$(eval odom_noise != '')" command="load" file="$(arg odom_noise)"/>
    <param if="$(eval drive_speed != '')" name="max_linear_velocity" value="$(arg drive_speed)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="mapping" args="load explorer_mapping/MappingNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/mapping.yaml"/>
    <param name="save_path" value="$(arg results_dir)/map"/>
    <param if="$(eval scan_matching_used != '')" name="scan_matching" value="$(arg scan_matching_used)"/>
  </node>

  <node pkg="explorer_sim" type="waypoint_driver.py" name="driver" output="screen">
    <param name="route" value="$(arg route)"/>
    <param if="$(eval drive_speed != '')" name="max_linear_velocity" value="$(arg drive_speed)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explorer_bringup)/rviz/explorer.rviz"/>
</launch>
