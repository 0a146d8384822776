// sim_node, the executable: the simulator's ROS face (sim_node.h) in a process of its own.
//   rosrun omni_gait sim_node        (or roslaunch omni_gait sim.launch)
// Bad start-up input (robot_description, the configuration files, parameters): one FATAL line,
// exit status 1.
#include <ros/ros.h>

#include <string>

#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  std::string error;
  std::unique_ptr<omni_gait::sim::Simulator> sim = omni_gait::sim::createSimulator(nh, pnh, &error);
  if (!sim) {
    ROS_FATAL("sim_node: %s", error.c_str());
    return 1;
  }
  omni_gait::sim::SimNode node(nh, pnh, std::move(sim), ros::getGlobalCallbackQueue());
  node.run();
  return 0;
}
