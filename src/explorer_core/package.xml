<?xml version="1.0"?>
<package format="3">
  <name>explorer_core</name>
  <version>0.1.0</version>
  <description>
    ROS-free core of explorer: occupancy grid geometry and world/cell conversion, map_server-format
    map loading and saving, obstacle inflation by distance transform, exact cell traversal and ray
    casting. Used by every other explorer package.
  </description>
  <maintainer email="explorer@example.com">explorer developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
