<?xml version="1.0"?>
<package format="3">
  <name>explorer_sim</name>
  <version>0.1.0</version>
  <description>
    Stage-style 2D simulator of a TurtleBot 2 (Kobuki base) with a planar lidar on a map_server
    world: differential-drive kinematics with limits, disc collision model with a contact counter,
    lidar by ray casting with noise, odometry with optional noise and drift, /clock with a speed
    factor. A ROS-free core and a nodelet (also as the node simulator_node); a scripted waypoint driver.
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
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
