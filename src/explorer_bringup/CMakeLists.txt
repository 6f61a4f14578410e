cmake_minimum_required(VERSION 3.10)
project(explorer_bringup)

find_package(catkin REQUIRED COMPONENTS roslaunch)
catkin_package()

# config/ and maps/ are links to the workspace's top-level folders; installed as real copies.
install(DIRECTORY launch rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/../../config/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/../../maps/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/maps)

if(CATKIN_ENABLE_TESTING)
  roslaunch_add_file_check(launch)
endif()
