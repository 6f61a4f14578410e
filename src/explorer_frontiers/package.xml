<?xml version="1.0"?>
<package format="3">
  <name>explorer_frontiers</name>
  <version>0.1.0</version>
  <description>
    Frontier-based exploration targets: detection on the dilated occupancy grid, connected-component
    clustering, viewpoints, wavefront reachability, ray-cast information gain and goal selection
    (nearest, farthest, combined cost; blacklist; hysteresis). A ROS-free core and a thin nodelet.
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
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
