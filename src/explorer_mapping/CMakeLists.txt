cmake_minimum_required(VERSION 3.10)
project(explorer_mapping)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS explorer_core explorer_msgs explorer_ros roscpp nodelet pluginlib message_filters tf2_ros
  geometry_msgs nav_msgs sensor_msgs std_srvs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS})

find_package(Ceres REQUIRED)

# ROS-free core: links explorer_core and Ceres (the scan matcher's refinement).
add_library(${PROJECT_NAME} src/log_odds_mapper.cpp src/scan_matcher.cpp src/ceres_refinement.cpp
  src/motion_filter.cpp src/matching_mapper.cpp src/node_params.cpp)
target_link_libraries(${PROJECT_NAME} ${explorer_core_LIBRARIES} Ceres::ceres)

add_library(${PROJECT_NAME}_nodelet src/mapping_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# Benchmark (not a test): scripts/bench.d/mapper runs it.
add_executable(bench_mapper src/bench_mapper.cpp)
target_link_libraries(bench_mapper ${PROJECT_NAME})
add_executable(bench_scan_matcher src/bench_scan_matcher.cpp)
target_link_libraries(bench_scan_matcher ${PROJECT_NAME})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet bench_mapper bench_scan_matcher
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# libFuzzer harness of scan integration (only with -DEXPLORER_FUZZ=ON and clang).
explorer_add_fuzzer(fuzz_scan_integration fuzz/fuzz_scan_integration.cpp ${PROJECT_NAME})

if(CATKIN_ENABLE_TESTING)
  find_package(yaml-cpp REQUIRED)
  find_package(rostest REQUIRED)
  # Target names carry the package name: plain test_* names clash across packages in one workspace.
  catkin_add_gtest(${PROJECT_NAME}_test_log_odds_mapper test/test_log_odds_mapper.cpp)
  target_link_libraries(${PROJECT_NAME}_test_log_odds_mapper ${PROJECT_NAME})
  catkin_add_gtest(${PROJECT_NAME}_test_scan_matcher test/test_scan_matcher.cpp)
  target_link_libraries(${PROJECT_NAME}_test_scan_matcher ${PROJECT_NAME})
  catkin_add_gtest(${PROJECT_NAME}_test_config test/test_config.cpp)
  target_compile_definitions(${PROJECT_NAME}_test_config PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(${PROJECT_NAME}_test_config ${PROJECT_NAME} yaml-cpp)
  catkin_add_gtest(${PROJECT_NAME}_test_office_mapping test/test_office_mapping.cpp)
  target_compile_definitions(${PROJECT_NAME}_test_office_mapping PRIVATE MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../maps")
  target_link_libraries(${PROJECT_NAME}_test_office_mapping ${PROJECT_NAME} yaml-cpp)

  # Bag generated in the test, played with rosbag play --clock.
  add_rostest_gtest(${PROJECT_NAME}_test_bag_mapping test/bag_mapping.test test/test_bag_mapping.cpp)
  target_compile_definitions(${PROJECT_NAME}_test_bag_mapping PRIVATE TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
  target_link_libraries(${PROJECT_NAME}_test_bag_mapping ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_bag_mapping ${PROJECT_NAME}_nodelet)
  add_rostest(test/bag_mapping_matching.test DEPENDENCIES ${PROJECT_NAME}_test_bag_mapping)
  # Scripted drive: needs explorer_sim (simulator nodelet, waypoint_driver.py) and maps/office*.yaml.
  add_rostest_gtest(${PROJECT_NAME}_test_office_drive test/office_drive.test test/test_office_drive.cpp)
  target_link_libraries(${PROJECT_NAME}_test_office_drive ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_office_drive ${PROJECT_NAME}_nodelet)
endif()
