cmake_minimum_required(VERSION 3.10)
project(explorer)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(CATKIN_DEPS explorer_core explorer_msgs explorer_ros actionlib geometry_msgs move_base_msgs nav_msgs nodelet
    pluginlib roscpp std_msgs std_srvs tf2_ros visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES explorer_loop explorer_nodelet
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: the state machine, the bounding polygon and the run report.
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(yaml-cpp REQUIRED)
include_directories(${OpenCV_INCLUDE_DIRS})
add_library(explorer_loop src/escape.cpp src/exploration_loop.cpp src/exploration_report.cpp)
target_link_libraries(explorer_loop ${catkin_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)

add_library(explorer_nodelet src/exploration_nodelet.cpp)
target_link_libraries(explorer_nodelet explorer_loop ${catkin_LIBRARIES})
add_dependencies(explorer_nodelet ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/plot_results.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS explorer_loop explorer_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t escape exploration_loop exploration_report polygon)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} explorer_loop)
  endforeach()
  # The robot profile + config/explorer.yaml against the struct defaults.
  catkin_add_gtest(${PROJECT_NAME}_test_params test/test_params.cpp)
  target_link_libraries(${PROJECT_NAME}_test_params explorer_loop yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_params PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
endif()
