<!-- Autonomous exploration on a real Kobuki TurtleBot 2: the Kobuki base (kobuki_node), a lidar
     driver, the robot model's frames, and the same stack as explore_sim.launch (mapping, frontiers,
     planner, controller, the exploration loop) in one nodelet manager. Ends by itself when the
     exploration completes, fails or reaches max_time; results_dir then holds the same files as in
     the simulator (collisions are not counted: no contact sensor is wired in).
       roslaunch explorer_bringup explore_robot.launch lidar:=<rplidar|hokuyo|lds> slam:=<false|true>
         rviz:=<true|false> strategy:=<nearest|farthest|combined|tour> results_dir:=<dir> max_time:=<s>
         [lidar_port:=/dev/...] [lidar_frame:=laser] [kobuki_port:=/dev/kobuki]
     slam:=true: our mapper is not started; an external SLAM (gmapping, slam_toolbox, cartographer)
     must publish /map and the tf map -> odom (README "Real TurtleBot").
     resume:=DIR continues a run that was stopped or crashed from DIR's files: the mapper starts from
     DIR/map.yaml with map -> odom at the last pose of DIR/path.csv, so the robot must stand where
     that run left it (its odometry restarts at zero; after a crash the pose is the last
     checkpoint's). With slam:=true only the report goes on.
     The drivers come from .rosinstall (they are not in Debian). -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="robot_profile" default="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
  <arg name="lidar" default="rplidar" doc="rplidar | hokuyo | lds"/>
  <arg name="lidar_port" default="" doc="lidar serial device; empty: the one in config/lidar_LIDAR.yaml"/>
  <arg name="lidar_frame" default="laser" doc="frame_id of the scans; the URDF's lidar link is laser"/>
  <arg name="kobuki_port" default="" doc="Kobuki serial device; empty: config/kobuki.yaml (/dev/kobuki)"/>
  <arg name="slam" default="false" doc="true: an external SLAM publishes /map and map -> odom"/>
  <arg name="rviz" default="false"/>
  <arg name="scan_matching" default="" doc="true | false overrides mapping.yaml's scan_matching; empty: mapping.yaml's"/>
  <arg name="headless" default="true" doc="no windows at all (rviz:=true overrides)"/>
  <arg name="strategy" default="" doc="frontier selection: nearest | farthest | combined | tour; empty: frontiers.yaml's"/>
  <arg name="resume" default="" doc="a results folder (a checkpoint, or a stopped run) to continue from: its map is the
       prior, the robot stands at its last pose, and the report goes on; results_dir defaults to it"/>
  <arg name="results_dir" default="$(eval resume if resume != '' else optenv('HOME', '/tmp') + '/explorer_results')"/>
  <arg name="max_time" default="1800" doc="[s] exploration time limit (0: none)"/>
  <arg name="seed" default="1"/>
  <arg name="return_to_start" default="false" doc="drive back to the start pose once exploration is complete"/>
  <arg name="end_on_done" default="true" doc="false: keep running after the results are written"/>

  <param name="/use_sim_time" value="false"/>
  <param name="robot_description" textfile="$(find explorer_bringup)/urdf/turtlebot2.urdf"/>
  <!-- base_footprint -> base_link -> laser and the plates; the Kobuki publishes odom -> base_footprint. -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="6"/>
  </node>

  <include file="$(find explorer_bringup)/launch/include/kobuki.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="manager" value="manager"/>
    <arg name="port" value="$(arg kobuki_port)"/>
    <arg name="cmd_vel_topic" value="/cmd_vel"/>
  </include>

  <!-- A lidar value without a launch/include/lidar_<value>.launch stops roslaunch with that path. -->
  <include file="$(find explorer_bringup)/launch/include/lidar_$(arg lidar).launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="port" value="$(arg lidar_port)"/>
    <arg name="frame" value="$(arg lidar_frame)"/>
    <arg name="scan_topic" value="/scan"/>
  </include>

  <include file="$(find explorer_bringup)/launch/include/stack.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="robot_profile" value="$(arg robot_profile)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="max_time" value="$(arg max_time)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="use_mapping" value="$(eval not slam)"/>
    <arg name="return_to_start" value="$(arg return_to_start)"/>
    <arg name="scan_matching" value="$(arg scan_matching)"/>
    <arg name="resume" value="$(arg resume)"/>
    <arg name="end_on_done" value="$(arg end_on_done)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explorer_bringup)/rviz/explorer.rviz"/>
</launch>
