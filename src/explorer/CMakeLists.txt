cmake_minimum_required(VERSION 3.10)
project(explorer)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS explorer_core)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES explorer_loop
  CATKIN_DEPENDS explorer_core
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: the state machine and the report.
add_library(explorer_loop src/exploration_loop.cpp src/exploration_report.cpp)
target_link_libraries(explorer_loop ${catkin_LIBRARIES})

install(TARGETS explorer_loop
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t exploration_loop exploration_report)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} explorer_loop)
  endforeach()
endif()
