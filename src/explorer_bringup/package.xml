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
  <exec_depend>rviz</exec_depend>
  <test_depend>explorer_core</test_depend>
  <test_depend>explorer_msgs</test_depend>
  <test_depend>libopencv-dev</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>yaml-cpp</test_depend>
</package>
