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
  <test_depend>gtest</test_depend>
</package>
