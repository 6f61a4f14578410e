<?xml version="1.0"?>
<package format="3">
  <name>explorer</name>
  <version>0.1.0</version>
  <description>
    The exploration loop of explorer: a state machine that picks frontiers, sends them to the
    planner, watches progress, blacklists failures and ends with a saved map and a report.
  </description>
  <maintainer email="explorer@example.com">explorer developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>explorer_core</depend>
  <depend>explorer_msgs</depend>
  <depend>explorer_ros</depend>
  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
