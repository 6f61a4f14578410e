<?xml version="1.0"?>
<package format="3">
  <name>explorer_ros</name>
  <version>0.1.0</version>
  <description>
    The thin ROS layer shared by explorer's nodelets: conversions between explorer_core types and
    ROS messages (OccupancyGrid, Pose, Path) and tf2 pose lookups. No algorithm lives here.
  </description>
  <maintainer email="explorer@example.com">explorer developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>explorer_core</depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <test_depend>gtest</test_depend>
</package>
