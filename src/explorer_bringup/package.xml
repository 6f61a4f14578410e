<?xml version="1.0"?>
<package format="3">
  <name>explorer_bringup</name>
  <version>0.1.0</version>
  <description>
    Launch files, RViz configuration and robot description (Kobuki TurtleBot 2 with a lidar) of
    explorer, and the whole-system rostests. config/ and maps/ are the workspace's own.
  </description>
  <maintainer email="explorer@example.com">explorer developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roslaunch</build_depend>
  <exec_depend>explorer</exec_depend>
  <exec_depend>explorer_controller</exec_depend>
  <exec_depend>explorer_frontiers</exec_depend>
  <exec_depend>explorer_mapping</exec_depend>
  <exec_depend>explorer_planner</exec_depend>
  <exec_depend>explorer_sim</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <!-- explore_robot.launch's lidar drivers (released for Noetic; on Debian they come from
       .rosinstall). kobuki_node is not listed: it has no Noetic release (.rosinstall brings it) and
       is loaded by name into our nodelet manager. -->
  <exec_depend>hls_lfcd_lds_driver</exec_depend>
  <exec_depend>rplidar_ros</exec_depend>
  <exec_depend>urg_node</exec_depend>
  <test_depend>explorer_core</test_depend>
  <test_depend>explorer_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>libopencv-dev</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>python3-matplotlib</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>visualization_msgs</test_depend>
  <test_depend>yaml-cpp</test_depend>
</package>
