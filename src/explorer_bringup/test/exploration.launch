<!-- Shared by the whole-system .test files: explore_sim.launch on a world, and the test node that
     watches it from the outside (test_exploration.cpp documents the checks). -->
<launch>
  <arg name="name"/>
  <arg name="world"/>
  <arg name="x"/>
  <arg name="y"/>
  <arg name="yaw" default="0.0"/>
  <arg name="speed" default="6"/>
  <arg name="max_time" default="1500" doc="[sim s] the exploration's limit, and the test's bound"/>
  <arg name="expect_done" default="true"/>
  <arg name="expected_outcomes" default="complete"/>
  <arg name="min_coverage" default="0.95"/>
  <arg name="min_distance" default="1.0"/>
  <arg name="watch_time" default="120"/>
  <arg name="grow_after" default="0"/>
  <arg name="min_known_growth" default="1.0"/>
  <arg name="expect_unreachable_frontier" default="false"/>
  <arg name="return_to_start" default="false"/>
  <arg name="min_sim_time" default="0" doc="[sim s] the exploration must last at least this long (faults injected)"/>
  <arg name="time_limit" default="600" doc="[wall s]"/>
  <arg name="teleop_at" default="0" doc="[sim s] of exploration: the test node drives the robot from then ..."/>
  <arg name="teleop_duration" default="0" doc="[sim s] ... for this long (0: never)"/>
  <arg name="expect_controller_message" default="" doc="a /controller/status message must hold this"/>
  <arg name="odom_noise" default="" doc="a YAML of odometry error over sim.yaml (explore_sim.launch's odom_noise)"/>
  <arg name="scan_matching" default="" doc="true | false over mapping.yaml's; empty: mapping.yaml's"/>
  <arg name="max_pose_error" default="0" doc="[m] bound on the RMS error of the pose estimate (0: not checked)"/>
  <arg name="results_dir" default="$(optenv ROS_HOME /tmp)/explorer_tests/$(arg name)"/>

  <include file="$(find explorer_bringup)/launch/explore_sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="max_time" value="$(arg max_time)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="end_on_done" value="false"/>
    <arg name="return_to_start" value="$(arg return_to_start)"/>
    <arg name="odom_noise" value="$(arg odom_noise)"/>
    <arg name="scan_matching" value="$(arg scan_matching)"/>
  </include>

  <test test-name="$(arg name)" pkg="explorer_bringup" type="explorer_bringup_test_exploration"
        time-limit="$(arg time_limit)">
    <rosparam command="load" file="$(find explorer_bringup)/config/turtlebot2_kobuki.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg x)"/>
    <param name="start_y" value="$(arg y)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="expect_done" value="$(arg expect_done)"/>
    <param name="expected_outcomes" value="$(arg expected_outcomes)"/>
    <param name="min_coverage" value="$(arg min_coverage)"/>
    <!-- max_time ends the run at the first loop step after it: a few seconds of slack. -->
    <param name="max_sim_time" value="$(eval float(arg('max_time')) + 10.0)"/>
    <param name="min_distance" value="$(arg min_distance)"/>
    <param name="watch_time" value="$(arg watch_time)"/>
    <param name="grow_after" value="$(arg grow_after)"/>
    <param name="min_known_growth" value="$(arg min_known_growth)"/>
    <param name="expect_unreachable_frontier" value="$(arg expect_unreachable_frontier)"/>
    <param name="expect_return" value="$(arg return_to_start)"/>
    <param name="min_sim_time" value="$(arg min_sim_time)"/>
    <param name="wall_timeout" value="$(eval arg('time_limit') - 20)"/>
    <param name="max_pose_error" value="$(arg max_pose_error)"/>
    <param name="teleop_at" value="$(arg teleop_at)"/>
    <param name="teleop_duration" value="$(arg teleop_duration)"/>
    <param name="expect_controller_message" value="$(arg expect_controller_message)"/>
  </test>
</launch>
