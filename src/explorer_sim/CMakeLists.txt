cmake_minimum_required(VERSION 3.10)
project(explorer_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS explorer_core explorer_msgs explorer_ros roscpp nodelet pluginlib tf2_ros geometry_msgs
    nav_msgs sensor_msgs std_msgs std_srvs rosgraph_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: links explorer_core only.
add_library(${PROJECT_NAME}
  src/laser_model.cpp
  src/odometry_model.cpp
  src/params.cpp
  src/simulator.cpp
  src/world.cpp
)
target_link_libraries(${PROJECT_NAME} ${catkin_LIBRARIES})

add_library(${PROJECT_NAME}_nodelet src/simulator_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

add_executable(simulator_node src/simulator_node.cpp)
target_link_libraries(simulator_node ${catkin_LIBRARIES})

# Benchmark (not a test): real-time factor of the whole nodelet, see scripts/bench.d/sim.
add_executable(sim_bench src/sim_bench.cpp)
target_link_libraries(sim_bench ${PROJECT_NAME} ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(sim_bench ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/waypoint_driver.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS simulator_node sim_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t kinematics laser world simulator params boundary thin_walls)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(${PROJECT_NAME}_test_${t} ${PROJECT_NAME} yaml-cpp)
  endforeach()
  target_compile_definitions(${PROJECT_NAME}_test_params PRIVATE
    SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/sim.yaml"
    ODOM_KOBUKI_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/sim_odom_kobuki.yaml"
    PROFILE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/turtlebot2_kobuki.yaml")

  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_simulator_ros test/simulator.test test/test_simulator_ros.cpp)
  target_link_libraries(${PROJECT_NAME}_test_simulator_ros ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_simulator_ros ${catkin_EXPORTED_TARGETS} simulator_node ${PROJECT_NAME}_nodelet)
  add_rostest_gtest(${PROJECT_NAME}_test_waypoint_driver test/waypoint_driver.test test/test_waypoint_driver.cpp)
  target_link_libraries(${PROJECT_NAME}_test_waypoint_driver ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_waypoint_driver ${catkin_EXPORTED_TARGETS} simulator_node ${PROJECT_NAME}_nodelet)
endif()
