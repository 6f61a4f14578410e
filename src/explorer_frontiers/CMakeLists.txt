cmake_minimum_required(VERSION 3.10)
project(explorer_frontiers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS explorer_core explorer_msgs explorer_ros roscpp nodelet pluginlib tf2_ros nav_msgs geometry_msgs
  visualization_msgs std_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: links explorer_core, OpenCV and yaml-cpp only (no roscpp symbols are used).
add_library(${PROJECT_NAME}
  src/frontier_detector.cpp
  src/frontier_params.cpp
  src/frontier_pipeline.cpp
  src/frontier_selection.cpp
  src/frontier_tour.cpp
  src/params_yaml.cpp
)
target_link_libraries(${PROJECT_NAME} ${explorer_core_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)

add_library(${PROJECT_NAME}_nodelet src/frontier_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# Plain benchmark executable (not a test): scripts/bench.d/frontiers runs it.
add_executable(bench_frontiers bench/bench_frontiers.cpp)
target_link_libraries(bench_frontiers ${PROJECT_NAME})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_frontiers RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# libFuzzer harness of the frontier pipeline (only with -DEXPLORER_FUZZ=ON and clang).
explorer_add_fuzzer(fuzz_frontiers fuzz/fuzz_frontiers.cpp ${PROJECT_NAME})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  foreach(t detector incremental selection params tour)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ${PROJECT_NAME})
  endforeach()
  target_link_libraries(${PROJECT_NAME}_test_params yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_params PRIVATE
    FRONTIERS_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_compile_definitions(${PROJECT_NAME}_test_incremental PRIVATE
    FRONTIERS_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../maps")
  add_rostest_gtest(test_frontier_nodelet test/frontier_nodelet.test test/test_frontier_nodelet.cpp)
  target_link_libraries(test_frontier_nodelet ${catkin_LIBRARIES})
  add_dependencies(test_frontier_nodelet ${catkin_EXPORTED_TARGETS})
  add_rostest(test/frontier_time_jump.test DEPENDENCIES test_frontier_nodelet)
endif()
