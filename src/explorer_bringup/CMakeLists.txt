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
  roslaunch_add_file_check(launch)
endif()
