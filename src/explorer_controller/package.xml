<?xml version="1.0"?>
<package format="3">
  <name>explorer_controller</name>
  <version>0.1.0</version>
  <description>
    Local controller of explorer: adaptive pure pursuit (lookahead scaled with speed, speed
    regulated by curvature, heading error and obstacle proximity, rotation in place, a holding final
    turn) with a swept-disc collision check against the lidar and the map. ROS-free core plus a
    thin nodelet publishing cmd_vel at a fixed rate.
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
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>libopencv-dev</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <build_depend>ompl</build_depend>  <!-- benchmark and tests only -->
  <test_depend>yaml-cpp</test_depend>
  <test_depend>explorer_sim</test_depend>
  <test_depend>std_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
