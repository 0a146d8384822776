// nodelet_host: a nodelet manager that loads the nodelets named on its command line itself, so that
// no loader process (`nodelet load`, a ROS node of its own that also follows /clock) is needed.
// The arguments are NAME=TYPE pairs:
//   rosrun omni_gait nodelet_host sim_node=omni_gait/SimNodelet gait_node=omni_gait/GaitNodelet
// Each nodelet is loaded as /NAME (its private parameters under /NAME/, loaded beforehand, e.g.
// <rosparam ns="sim_node"> in a launch file), in the order given, through pluginlib as `nodelet
// load` would; the host also offers the standard manager services (~load_nodelet, ...), so more
// nodelets can be loaded into it. A nodelet that fails to load (its own FATAL line, e.g. a bad
// parameter): one line naming it, exit status 1.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "omni_gait_manager");
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  std::vector<std::pair<std::string, std::string>> nodelets;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::size_t eq = args[i].find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == args[i].size()) {
      ROS_FATAL("nodelet_host: argument '%s' is not NAME=TYPE (e.g. sim_node=omni_gait/SimNodelet)", args[i].c_str());
      return 1;
    }
    nodelets.emplace_back(args[i].substr(0, eq), args[i].substr(eq + 1));
  }
  nodelet::Loader loader;  // the manager's services in its private namespace, its worker threads
  for (const auto& n : nodelets) {
    const std::string name = ros::names::resolve(n.first);
    if (!loader.load(name, n.second, nodelet::M_string(), nodelet::V_string())) {
      ROS_FATAL("nodelet_host: cannot load %s as %s (see the line before)", n.second.c_str(), name.c_str());
      return 1;
    }
  }
  ros::spin();
  return 0;
}
