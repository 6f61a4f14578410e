cmake_minimum_required(VERSION 3.10)
project(explorer_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
# catkin_package(DEPENDS) reads <name>_LIBRARIES; OpenCV's config names them OpenCV_LIBS.
set(OpenCV_LIBRARIES ${OpenCV_LIBS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  DEPENDS OpenCV
  CFG_EXTRAS explorer_fuzz.cmake
)
include(cmake/explorer_fuzz.cmake)

include_directories(include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

add_library(${PROJECT_NAME}
  src/bit_rows.cpp
  src/distance_ray_caster.cpp
  src/grid.cpp
  src/grid_search.cpp
  src/inflation.cpp
  src/map_io.cpp
  src/open_tour.cpp
  src/results_io.cpp
)
target_link_libraries(${PROJECT_NAME} ${OpenCV_LIBS} yaml-cpp)

# The seeable-area scorer of scripts/bench explore: a ROS-free command-line tool on the core's ray
# casting and map loading; its code stays out of the library, which no node needs it in.
add_library(${PROJECT_NAME}_seeable STATIC tools/seeable_area.cpp)
target_link_libraries(${PROJECT_NAME}_seeable ${PROJECT_NAME} ${OpenCV_LIBS})
add_executable(seeable_area tools/seeable_area_main.cpp)
target_link_libraries(seeable_area ${PROJECT_NAME}_seeable ${PROJECT_NAME} ${OpenCV_LIBS})
# The oracle tour of scripts/bench explore (issue #11), on the seeable area's visibility and poses.
add_library(${PROJECT_NAME}_oracle STATIC tools/oracle_tour.cpp)
target_link_libraries(${PROJECT_NAME}_oracle ${PROJECT_NAME}_seeable ${PROJECT_NAME} ${OpenCV_LIBS})
add_executable(oracle_tour tools/oracle_tour_main.cpp)
target_link_libraries(oracle_tour ${PROJECT_NAME}_oracle ${PROJECT_NAME}_seeable ${PROJECT_NAME} ${OpenCV_LIBS})

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS seeable_area oracle_tour RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
  PATTERN fuzz_input.h EXCLUDE)

# libFuzzer harness of the map loader (only with -DEXPLORER_FUZZ=ON and clang).
explorer_add_fuzzer(fuzz_map_load fuzz/fuzz_map_load.cpp ${PROJECT_NAME})

if(CATKIN_ENABLE_TESTING)
  foreach(t grid grid_search ray_casting distance_ray_caster inflation map_io bit_rows results_io)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/test_${t}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(${PROJECT_NAME}_test_${t} ${PROJECT_NAME})
  endforeach()
  # The robot profile's defaults against config/turtlebot2_kobuki.yaml.
  catkin_add_gtest(${PROJECT_NAME}_test_robot_profile test/test_robot_profile.cpp)
  target_link_libraries(${PROJECT_NAME}_test_robot_profile yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_robot_profile PRIVATE
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  catkin_add_gtest(${PROJECT_NAME}_test_seeable_area test/test_seeable_area.cpp)
  target_link_libraries(${PROJECT_NAME}_test_seeable_area ${PROJECT_NAME}_seeable ${PROJECT_NAME})
  target_include_directories(${PROJECT_NAME}_test_seeable_area PRIVATE tools)
  catkin_add_gtest(${PROJECT_NAME}_test_oracle_tour test/test_oracle_tour.cpp)
  target_link_libraries(${PROJECT_NAME}_test_oracle_tour ${PROJECT_NAME}_oracle ${PROJECT_NAME}_seeable ${PROJECT_NAME})
  target_include_directories(${PROJECT_NAME}_test_oracle_tour PRIVATE tools)
endif()
