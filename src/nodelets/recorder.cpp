// omni_gait/RecorderNodelet: run_scenario's per-period recording inside the nodes' process.
//
// In a lock-stepped run through ROS, run_scenario needs every control period's ground truth, gait
// state, measured joints and joint targets. Subscribed to by the runner over TCP, those are five
// messages per period that sim_node and gait_node must serialize and roscpp's network thread must
// send, on the CPU the lock-step runs on. This nodelet, loaded into the same manager after
// omni_gait/SimNodelet and omni_gait/GaitNodelet, subscribes to them intra-process through an
// InlineCallbackQueue (node/inline_queue.h): each callback runs inside its publisher's publish()
// and copies a few numbers of the shared message, no serialization, no thread hand-off. It
// publishes what it gathered as one omni_gait/RunRecord on ~record every kBatchPeriods gait
// states, when sim_node's ~fall_reason arrives, and when sim_node holds (~holding): with
// gait_node's ~tick_on_clock every message of a period is published in sim_node's thread in a
// fixed order (joint_states, ground truth, fall reason, /clock -> the tick -> joint_targets,
// ~state; then ~holding), so each batch holds every record published before it.
//
// Parameters: none. Topics: /sim_node/ground_truth, /gait_node/state, /joint_states,
// /joint_targets, /sim_node/fall_reason, /sim_node/holding in; ~record out.
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt32.h>

#include <boost/make_shared.hpp>

#include <mutex>
#include <string>

#include "node/inline_queue.h"
#include "omni_gait/GaitState.h"
#include "omni_gait/RunRecord.h"

namespace omni_gait {

class RecorderNodelet : public nodelet::Nodelet {
 public:
  ~RecorderNodelet() override {
    // First: unsubscribing waits for a callback that runs (in its publisher's thread).
    for (ros::Subscriber* s : {&gt_sub_, &state_sub_, &js_sub_, &target_sub_, &reason_sub_, &holding_sub_})
      s->shutdown();
  }

 private:
  static constexpr std::size_t kBatchPeriods = 50;  // gait states per batch (0.5 s at 100 Hz)

  void onInit() override {
    ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    batch_ = boost::make_shared<omni_gait::RunRecord>();
    gt_sub_ = subscribe(nh, "/sim_node/ground_truth", &RecorderNodelet::onGroundTruth);
    state_sub_ = subscribe(nh, "/gait_node/state", &RecorderNodelet::onState);
    js_sub_ = subscribe(nh, "joint_states", &RecorderNodelet::onJointStates);
    target_sub_ = subscribe(nh, "joint_targets", &RecorderNodelet::onTargets);
    reason_sub_ = subscribe(nh, "/sim_node/fall_reason", &RecorderNodelet::onFallReason);
    holding_sub_ = subscribe(nh, "/sim_node/holding", &RecorderNodelet::onHolding);
    // Last: a subscriber of ~record (the runner waits for its connection before the run starts)
    // finds every subscription above in place (a topic published in this process is connected at
    // subscribe() already).
    pub_ = pnh.advertise<omni_gait::RunRecord>("record", 1000);
  }

  template <class M>
  ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic,
                            void (RecorderNodelet::*callback)(const boost::shared_ptr<M const>&)) {
    return node::subscribeVia(nh, topic, 1000, callback, this, &inline_queue_);
  }

  void onGroundTruth(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    batch_->gt_stamp.push_back(m->header.stamp);
    const auto& p = m->pose.pose;
    for (double v : {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z,
                     p.orientation.w})
      batch_->gt_pose.push_back(v);
    last_gt_stamp_ = m->header.stamp;
  }

  void onState(const omni_gait::GaitState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    batch_->state_stamp.push_back(m->header.stamp);
    batch_->state_tau.push_back(m->tau);
    batch_->state_motion.push_back(m->motion_state);
    if (batch_->state_stamp.size() >= kBatchPeriods) flush(0);
  }

  void onJointStates(const sensor_msgs::JointState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    append(*m, &batch_->measured_names, &batch_->measured_stamp, &batch_->measured_position);
  }

  void onTargets(const sensor_msgs::JointState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    append(*m, &batch_->target_names, &batch_->target_stamp, &batch_->target_position);
  }

  void onFallReason(const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    batch_->fall_reason.push_back(m->data);
    batch_->fall_reason_stamp.push_back(last_gt_stamp_);
    flush(0);
  }

  void onHolding(const std_msgs::UInt32::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    flush(m->data);
  }

  /// A joint message's positions, in the order of its names; a message whose names differ from
  /// the batch's so far starts a new batch (the names hold for the whole batch).
  void append(const sensor_msgs::JointState& m, std::vector<std::string>* names, std::vector<ros::Time>* stamps,
              std::vector<double>* positions) {
    if (m.position.size() != m.name.size()) return;  // not a record the runner can use
    if (*names != m.name) {
      if (!stamps->empty()) flush(0);
      *names = m.name;
    }
    stamps->push_back(m.header.stamp);
    positions->insert(positions->end(), m.position.begin(), m.position.end());
  }

  /// Publishes the batch (with `holding`) and starts a new one with the same joint names.
  void flush(std::uint32_t holding) {
    if (!pub_) return;  // a latched ~fall_reason delivered while subscribing, before the advertise
    batch_->holding = holding;
    pub_.publish(batch_);
    auto next = boost::make_shared<omni_gait::RunRecord>();
    next->measured_names = batch_->measured_names;
    next->target_names = batch_->target_names;
    batch_ = next;
  }

  node::InlineCallbackQueue inline_queue_;
  std::mutex mutex_;  // the callbacks run in their publishers' threads (in a lock-stepped run, one)
  ros::Publisher pub_;
  ros::Subscriber gt_sub_, state_sub_, js_sub_, target_sub_, reason_sub_, holding_sub_;
  boost::shared_ptr<omni_gait::RunRecord> batch_;
  ros::Time last_gt_stamp_;
};

}  // namespace omni_gait

PLUGINLIB_EXPORT_CLASS(omni_gait::RecorderNodelet, nodelet::Nodelet)
