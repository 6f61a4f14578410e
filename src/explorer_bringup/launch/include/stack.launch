<!-- The exploration stack shared by explore_sim.launch and explore_robot.launch: mapping (unless
     an external SLAM provides /map), frontiers, planner, controller, the exploration loop and the
     results plotter, loaded into the nodelet manager "manager". -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="robot_profile" default="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
  <arg name="strategy" default="" doc="empty: frontiers.yaml's"/>
  <arg name="results_dir" default="$(optenv HOME /tmp)/explorer_results"/>
  <arg name="max_time" default="0"/>
  <arg name="seed" default="1"/>
  <arg name="use_mapping" default="true" doc="false: an external SLAM publishes /map and map->odom"/>
  <arg name="contact_count" default="contact_count"/>
  <arg name="end_on_done" default="true" doc="the launch ends once the results are plotted"/>
  <arg name="return_to_start" default="false"/>
  <arg name="scan_matching" default="" doc="true | false overrides mapping.yaml's scan_matching; empty: mapping.yaml's"/>
  <arg name="resume" default="" doc="a results folder to continue: its map is the mapper's prior, its report goes on"/>

  <node if="$(arg use_mapping)" pkg="nodelet" type="nodelet" name="mapping"
        args="load explorer_mapping/MappingNodelet manager" output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/mapping.yaml"/>
    <param name="save_path" value="$(arg results_dir)/map"/>
    <param if="$(eval scan_matching != '')" name="scan_matching" value="$(arg scan_matching)"/>
    <param name="resume_dir" value="$(arg resume)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="frontiers" args="load explorer_frontiers/FrontierNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/frontiers.yaml"/>
    <param if="$(eval strategy != '')" name="strategy" value="$(arg strategy)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="planner" args="load explorer_planner/PlannerNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/planner.yaml"/>
    <param name="seed" value="$(arg seed)"/>
    <!-- Frontier viewpoints need a position, not a heading: a 360-degree lidar sees all round. -->
    <param name="use_goal_heading" value="false"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="controller" args="load explorer_controller/ControllerNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/controller.yaml"/>
    <remap from="path" to="/planner/path"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="explorer" args="load explorer/ExplorationNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/explorer.yaml"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="resume_dir" value="$(arg resume)"/>
    <param name="max_time" value="$(arg max_time)"/>
    <param name="return_to_start" value="$(arg return_to_start)"/>
    <remap from="frontiers" to="/frontiers/frontiers"/>
    <remap from="contact_count" to="$(arg contact_count)"/>
  </node>

  <!-- Makes the PNG plots once the loop reports done, then exits: the launch ends with it
       (unless end_on_done is false). -->
  <node pkg="explorer" type="plot_results.py" name="results_plotter" args="--ros" output="screen"
        required="$(arg end_on_done)">
    <param name="results_dir" value="$(arg results_dir)"/>
    <remap from="done" to="/explorer/done"/>
  </node>
</launch>
