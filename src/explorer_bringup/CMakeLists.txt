cmake_minimum_required(VERSION 3.10)
project(explorer_bringup)

find_package(catkin REQUIRED COMPONENTS roslaunch)
catkin_package()

# config/ and maps/ are links to the workspace's top-level folders; their real contents are installed.
install(DIRECTORY launch rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
foreach(dir config maps)
  get_filename_component(real_dir ${dir} REALPATH)
  # Deliberately outside the package: the workspace keeps one config/ and one maps/ for everything.
  #catkin_lint: ignore_once external_directory
  install(DIRECTORY ${real_dir}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every launch file whose packages are installed here. explore_robot.launch and the driver includes
  # name packages that only the robot has (.rosinstall): test/check_launch_files.py checks them the
  # same way, with stand-ins for the missing drivers, for every lidar and slam value.
  foreach(launch_file explore_sim.launch scripted_mapping.launch record.launch include/stack.launch)
    roslaunch_add_file_check(launch/${launch_file})
  endforeach()
  roslaunch_add_file_check(launch/playback.launch IGNORE_UNSET_ARGS)  # bag:= has no default
  catkin_run_tests_target(rosunit launch_files rosunit-launch_files.xml
    COMMAND "${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/check_launch_files.py --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-launch_files.xml")
  # A bag recorded from the simulator at test time, played through playback.launch.
  add_rostest(test/playback.test)
  # Ctrl-C, SIGTERM and SIGKILL in the middle of an exploration: the map and the report are there.
  add_rostest(test/shutdown.test)
  # RViz with rviz/explorer.rviz under Xvfb; the screenshot must show the map and the markers.
  add_rostest(test/rviz_screenshot.test)

  # Whole-system rostests: explorations in the simulator, watched from the outside.
  foreach(dep explorer_core explorer_msgs geometry_msgs nav_msgs roscpp std_msgs)
    find_package(${dep} REQUIRED)
    list(APPEND test_include_dirs ${${dep}_INCLUDE_DIRS})
    list(APPEND test_libraries ${${dep}_LIBRARIES})
  endforeach()
  find_package(yaml-cpp REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_exploration test/explore_office.test test/test_exploration.cpp)
  # The corpus's fast subset (maps/corpus, issue #10): worlds nobody tuned the stack to.
  foreach(test explore_maze annex_unreachable annex_start_at_wall annex_clutter annex_sensor_outages
               willow_clutter corpus_cave_small corpus_open_edge_small corpus_edge_wall_small
               corpus_clutter_small corpus_doors_small corpus_coarse_small boxed_in start_in_wall annex_teleop annex_frozen_odometry
               noisy_odometry)
    add_rostest(test/${test}.test DEPENDENCIES ${PROJECT_NAME}_test_exploration)
  endforeach()
  target_include_directories(${PROJECT_NAME}_test_exploration SYSTEM PRIVATE ${test_include_dirs})
  target_link_libraries(${PROJECT_NAME}_test_exploration ${test_libraries} yaml-cpp)
  target_compile_options(${PROJECT_NAME}_test_exploration PRIVATE -Wall -Wextra)
  add_dependencies(${PROJECT_NAME}_test_exploration ${explorer_msgs_EXPORTED_TARGETS})
endif()
