// Standalone simulator: hosts SimulatorNodelet in its own process (`rosrun explorer_sim simulator_node`).
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "sim");
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings());
  const nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "explorer_sim/SimulatorNodelet", remappings, args))
  {
    ROS_FATAL("sim: could not load explorer_sim/SimulatorNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
