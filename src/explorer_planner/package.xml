<?xml version="1.0"?>
<package format="3">
  <name>explorer_planner</name>
  <version>0.1.0</version>
  <description>
    Global planner: RRT* over forward-only Dubins curves (OMPL DubinsStateSpace) on the occupancy
    grid, with Dubins-aware shortcutting, typed failures and replanning; a ROS-free core and a
    nodelet with a move_base action server and a plan service.
  </description>
  <maintainer email="explorer@example.com">explorer developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>explorer_core</depend>
  <depend>explorer_msgs</depend>
  <depend>explorer_ros</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>ompl</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>explorer_sim</test_depend>
  <test_depend>explorer_controller</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
