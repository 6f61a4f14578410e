cmake_minimum_required(VERSION 3.10)
project(explorer_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS
  explorer_core explorer_msgs explorer_ros roscpp nodelet pluginlib actionlib move_base_msgs
  geometry_msgs nav_msgs visualization_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(ompl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)
# catkin_package(DEPENDS) reads <name>_LIBRARIES; OpenCV's config names them OpenCV_LIBS.
set(OpenCV_LIBRARIES ${OpenCV_LIBS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS OMPL OpenCV
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: OMPL, OpenCV, explorer_core, yaml-cpp (parameter files).
add_library(${PROJECT_NAME}_core
  src/planner_params.cpp
  src/map_snapshot.cpp
  src/dubins_planner.cpp
  src/navigation_session.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${catkin_LIBRARIES} ${OMPL_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})

# The nodelet: ROS interface only.
add_library(${PROJECT_NAME}_nodelet src/planner_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${catkin_LIBRARIES} pthread)
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# Benchmark (plain executable, not a test): scripts/bench planner.
add_executable(planner_bench src/planner_bench.cpp)
target_link_libraries(planner_bench ${PROJECT_NAME}_core)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS planner_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# libFuzzer harness of the validity checker, Dubins sampling and a short query (only with
# -DEXPLORER_FUZZ=ON and clang).
explorer_add_fuzzer(fuzz_planner fuzz/fuzz_planner.cpp ${PROJECT_NAME}_core)

if(CATKIN_ENABLE_TESTING)
  foreach(t planner params snapshot navigation_session)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(${PROJECT_NAME}_test_${t} ${PROJECT_NAME}_core)
  endforeach()
  target_link_libraries(${PROJECT_NAME}_test_params yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_params PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")

  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_nodelet test/planner_nodelet.test test/test_planner_nodelet.cpp)
  target_link_libraries(${PROJECT_NAME}_test_nodelet ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_nodelet ${PROJECT_NAME}_nodelet)
  add_rostest(test/planner_time_jump.test DEPENDENCIES ${PROJECT_NAME}_test_nodelet)
  # End to end with explorer_sim and explorer_controller (test dependencies).
  add_rostest_gtest(${PROJECT_NAME}_test_sim test/planner_sim.test test/test_planner_sim.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_sim ${PROJECT_NAME}_nodelet)
endif()
