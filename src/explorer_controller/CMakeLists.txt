cmake_minimum_required(VERSION 3.10)
project(explorer_controller)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS explorer_core explorer_msgs explorer_ros geometry_msgs nav_msgs nodelet pluginlib roscpp
  sensor_msgs tf2 tf2_ros visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(OpenCV REQUIRED COMPONENTS core)
# OMPL (Dubins curves) only for the benchmark and the closed-loop tests, not for the libraries.
find_package(ompl REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: links explorer_core (and through it OpenCV) only.
add_library(${PROJECT_NAME}_core
  src/adaptive_pure_pursuit.cpp
  src/collision_checker.cpp
  src/path_tracker.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${explorer_core_LIBRARIES} ${OpenCV_LIBS})

add_library(${PROJECT_NAME}_nodelet src/controller_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# Plain benchmark executable (not a test): scripts/bench.d/controller runs it.
add_executable(controller_bench bench/controller_bench.cpp bench/scenarios.cpp)
target_include_directories(controller_bench PRIVATE bench ${OMPL_INCLUDE_DIRS})
target_link_libraries(controller_bench ${PROJECT_NAME}_core ${OMPL_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS controller_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/fake_robot.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# libFuzzer harness of the path tracker and the controller (only with -DEXPLORER_FUZZ=ON and clang).
explorer_add_fuzzer(fuzz_path_tracker fuzz/fuzz_path_tracker.cpp ${PROJECT_NAME}_core)

if(CATKIN_ENABLE_TESTING)
  find_package(yaml-cpp REQUIRED)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  foreach(t regulation path_tracker collision_checker adaptive_pure_pursuit command_override odometry_watchdog)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ${PROJECT_NAME}_core)
  endforeach()
  # Closed loop with a unicycle integrator on lines, circles, S-curves and OMPL Dubins paths.
  catkin_add_gtest(${PROJECT_NAME}_test_closed_loop test/test_closed_loop.cpp bench/scenarios.cpp)
  target_include_directories(${PROJECT_NAME}_test_closed_loop PRIVATE bench ${OMPL_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_closed_loop ${PROJECT_NAME}_core ${OMPL_LIBRARIES})
  # Every shipped config through the yaml loader.
  catkin_add_gtest(${PROJECT_NAME}_test_config test/test_config.cpp)
  target_compile_definitions(${PROJECT_NAME}_test_config PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(${PROJECT_NAME}_test_config ${PROJECT_NAME}_core yaml-cpp)
  # The nodelet in a ROS graph, with a fake robot integrating cmd_vel.
  add_rostest_gtest(test_controller_follow test/controller_follow.test test/test_controller_follow.cpp)
  target_link_libraries(test_controller_follow ${catkin_LIBRARIES})
  add_dependencies(test_controller_follow ${PROJECT_NAME}_nodelet)
  # The nodelet driving explorer_sim's robot in the office world (test dependency explorer_sim).
  add_rostest_gtest(test_controller_sim test/controller_sim.test test/test_controller_sim.cpp)
  target_link_libraries(test_controller_sim ${catkin_LIBRARIES})
  add_dependencies(test_controller_sim ${PROJECT_NAME}_nodelet)
endif()
