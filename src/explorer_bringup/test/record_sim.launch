<!-- Test helper (make_sim_bag.py): a scripted drive in the simulator recorded by record.launch,
     as a robot's bag would be (/scan, /odom, /tf, /tf_static from robot_state_publisher). Ends when
     the driver has reached the last waypoint; the recorder then closes the bag. -->
<launch>
  <arg name="output" doc="bag file to write"/>
  <arg name="world" default="$(find explorer_bringup)/maps/apartment.yaml"/>
  <arg name="route" default="$(dirname)/apartment_part_route.yaml"/>
  <arg name="x" default="1.0"/>
  <arg name="y" default="3.0"/>
  <arg name="yaw" default="0.0"/>
  <arg name="speed" default="5.0"/>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find explorer_bringup)/urdf/turtlebot2.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="nodelet" type="nodelet" name="sim" args="standalone explorer_sim/SimulatorNodelet" output="screen"
        required="true">
    <rosparam command="load" file="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg x)"/>
    <param name="start_y" value="$(arg y)"/>
    <param name="start_yaw" value="$(arg yaw)"/>
    <param name="speed_factor" value="$(arg speed)"/>
    <param name="publish_static_tf" value="false"/>
    <!-- A little odometry error, as on a real base: the map must still come out. -->
    <param name="odom_linear_noise" value="0.005"/>
    <param name="odom_angular_noise" value="0.005"/>
  </node>

  <node pkg="explorer_sim" type="waypoint_driver.py" name="driver" output="screen" required="true">
    <param name="route" value="$(arg route)"/>
    <param name="exit_when_done" value="true"/>
  </node>

  <include file="$(find explorer_bringup)/launch/record.launch">
    <arg name="output" value="$(arg output)"/>
    <arg name="prefix" value="false"/>
  </include>
</launch>
