<!-- Autonomous exploration in the simulator: simulator, mapping, frontiers, planner, controller and
     the exploration loop in one nodelet manager. Ends by itself when the exploration completes,
     fails or reaches max_time; results_dir then holds map.pgm/.yaml, coverage.csv, path.csv,
     summary.yaml, coverage.png and path.png.
       roslaunch explorer_bringup explore_sim.launch world:=<map yaml> x:=<m> y:=<m> yaw:=<rad>
         rviz:=<true|false> speed:=<sim speed factor> strategy:=<nearest|farthest|combined|tour>
         results_dir:=<dir> max_time:=<sim s> resume:=<results dir>
     resume:=DIR continues a run from DIR's last checkpoint (or its stopped results): the robot
     starts at the last pose of DIR/path.csv, the mapper starts from DIR/map.yaml, and the report
     goes on in DIR (its earlier files are first copied into DIR/before_resume_<n>/). -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="robot_profile" default="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
  <arg name="world" default="$(find explorer_bringup)/maps/office.yaml"/>
  <arg name="x" default="1.5"/>
  <arg name="y" default="8.0"/>
  <arg name="yaw" default="0.0"/>
  <arg name="rviz" default="false"/>
  <arg name="odom_noise" default="" doc="a YAML of odometry error loaded over sim.yaml, e.g. config/sim_odom_kobuki.yaml; empty: perfect odometry"/>
  <arg name="scan_matching" default="" doc="true | false overrides mapping.yaml's scan_matching; empty: mapping.yaml's (true) with odom_noise, false with perfect odometry, where matching can only add error (docs/mapping.md)"/>
  <arg name="scan_matching_used" value="$(eval scan_matching if scan_matching != '' else ('' if odom_noise != '' else 'false'))"/>
  <arg name="headless" default="true" doc="no windows at all (rviz:=true overrides)"/>
  <arg name="speed" default="5.0" doc="sim seconds per wall second (0: as fast as possible)"/>
  <arg name="strategy" default="" doc="frontier selection: nearest | farthest | combined | tour; empty: frontiers.yaml's"/>
  <arg name="resume" default="" doc="a results folder (a checkpoint, or a stopped run) to continue from: its map is the
       prior, the robot stands at its last pose, and the report goes on; results_dir defaults to it"/>
  <arg name="results_dir" default="$(eval resume if resume != '' else optenv('HOME', '/tmp') + '/explorer_results')"/>
  <arg name="max_time" default="1800" doc="[sim s] exploration time limit (0: none)"/>
  <arg name="seed" default="1"/>
  <arg name="return_to_start" default="false" doc="drive back to the start pose once exploration is complete"/>
  <arg name="end_on_done" default="true" doc="false: keep running after the results are written (for tests)"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find explorer_bringup)/urdf/turtlebot2.urdf"/>
  <!-- The robot model's frames (base_footprint -> base_link -> laser) from their own process, as on
       the real robot; the simulator's static tf is off (its laser pose in sim.yaml is the same). -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="6"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="sim" args="load explorer_sim/SimulatorNodelet manager" output="screen"
        required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg x)"/>
    <param name="start_y" value="$(arg y)"/>
    <param name="start_yaw" value="$(arg yaw)"/>
    <param name="resume_dir" value="$(arg resume)"/>
    <param name="speed_factor" value="$(arg speed)"/>
    <param name="publish_static_tf" value="false"/>
    <param name="seed" value="$(arg seed)"/>
    <rosparam if="$(eval odom_noise != '')" command="load" file="$(arg odom_noise)"/>
  </node>

  <include file="$(find explorer_bringup)/launch/include/stack.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="robot_profile" value="$(arg robot_profile)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="max_time" value="$(arg max_time)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="contact_count" value="/sim/contact_count"/>
    <arg name="end_on_done" value="$(arg end_on_done)"/>
    <arg name="return_to_start" value="$(arg return_to_start)"/>
    <arg name="scan_matching" value="$(arg scan_matching_used)"/>
    <arg name="resume" value="$(arg resume)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explorer_bringup)/rviz/explorer.rviz"/>
</launch>
