// The two nodes as nodelets, to run in one process (a nodelet manager) where their messages to
// each other skip the network: omni_gait/SimNodelet (sim_node.h) and omni_gait/GaitNodelet
// (node/gait_node.h). Same parameters, topics and services as the executables sim_node and
// gait_node (each nodelet's private namespace is its name, e.g. /sim_node), e.g.
//   rosrun omni_gait nodelet_host sim_node=omni_gait/SimNodelet gait_node=omni_gait/GaitNodelet
// (nodelet_host.cpp; launch/nodelets.launch, run_scenario), or in any nodelet manager with one
//   rosrun nodelet nodelet load omni_gait/SimNodelet MANAGER __name:=sim_node
// per nodelet (launch/nodelets.launch says why run here prefers nodelet_host). Bad start-up input:
// one FATAL line, the same as the executable's, and the load fails (nodelet_host or the loader
// exits with an error).
// Differences from the executables: SimNodelet simulates in a thread of its own that serves its
// own callback queue between control periods (the executable: its main thread and the global
// queue); GaitNodelet's callbacks (cmd_vel, joint_states, imu, ~walk_in_place) run on the
// manager's threads (the executable: one spinner thread), and ~realtime_priority applies to its
// control thread only (the executable also raises roscpp's threads).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "node/gait_node.h"
#include "sim_node.h"

namespace omni_gait {

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override {
    if (node_) node_->requestStop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    nh.setCallbackQueue(&queue_);
    pnh.setCallbackQueue(&queue_);
    std::string error;
    std::unique_ptr<omni_gait::sim::Simulator> sim = omni_gait::sim::createSimulator(nh, pnh, &error);
    if (!sim) {
      ROS_FATAL("sim_node: %s", error.c_str());
      throw std::runtime_error("sim_node: " + error);
    }
    node_ = std::make_unique<omni_gait::sim::SimNode>(nh, pnh, std::move(sim), &queue_);
    thread_ = std::thread([this] { node_->run(); });
  }

  ros::CallbackQueue queue_;  // the simulator's subscriptions and services, served by thread_
  std::unique_ptr<omni_gait::sim::SimNode> node_;
  std::thread thread_;
};

class GaitNodelet : public nodelet::Nodelet {
 public:
  ~GaitNodelet() override {
    if (node_) node_->stop();
  }

 private:
  void onInit() override {
    auto node = std::make_unique<node::GaitNode>(getNodeHandle(), getPrivateNodeHandle());
    std::string error;
    if (!node->init(&error)) {
      ROS_FATAL("gait_node: %s", error.c_str());
      throw std::runtime_error("gait_node: " + error);
    }
    node_ = std::move(node);
    node_->start();
  }

  std::unique_ptr<node::GaitNode> node_;
};

}  // namespace omni_gait

PLUGINLIB_EXPORT_CLASS(omni_gait::SimNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(omni_gait::GaitNodelet, nodelet::Nodelet)
