cmake_minimum_required(VERSION 3.10)
project(explorer_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs nav_msgs)

add_message_files(FILES
  ContactEvent.msg
  ControllerStatus.msg
  ExplorationStatus.msg
  Frontier.msg
  FrontierArray.msg
  NavigationResult.msg
  PlannerStats.msg
)
add_service_files(FILES
  BlacklistGoal.srv
  GetFrontiers.srv
  PlanPath.srv
  SaveMap.srv
  SetRobotPose.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs nav_msgs)
