<?xml version="1.0"?>
<package format="3">
  <name>explorer_mapping</name>
  <version>0.1.0</version>
  <description>
    Log-odds occupancy-grid mapper for explorer: a ROS-free core (LogOddsMapper: inverse sensor
    model, exact ray traversal from explorer_core, growing or fixed map, dirty-region export; scan-to-map
    matching, correlative search and Ceres refinement, with a motion filter) and a
    nodelet that maps from scan and tf, live or under rosbag play --clock, publishes a latched /map
    and map -> odom, and saves the map in map_server format.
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
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>libceres-dev</depend>
  <test_depend>yaml-cpp</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>explorer_sim</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
