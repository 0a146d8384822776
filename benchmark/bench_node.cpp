// bench_node: latency and jitter of a running gait_node on loopback, wall time (no simulation).
//
//   roslaunch omni_gait bench_node.launch [samples:=500] [realtime_priority:=0]
//   (or, with gait_node already running: rosrun omni_gait bench_node [--samples N] [--rate HZ]
//    [--realtime-priority P]; realtime_priority:=P runs the node's control thread at SCHED_FIFO P,
//    its other threads at P - 1, and this program at P - 2)
//
// Latency: from publishing a cmd_vel to receiving the first joint_targets that reflects it. The
// gait node steps in place (~walk_in_place), where both hip yaw targets are exactly 0; a turning
// command makes them non-zero in the very next tick (swing yaw offset sigma |Vphi| C16, eq. (14)),
// so the first message with a non-zero hip yaw is the one that reflects the command. Then a zero
// command returns them to 0 and the next sample starts after a random delay (uniform phase
// against the ticks).
// Jitter: |interval - 1/rate| of consecutive joint_targets stamps (the tick times, as taken by
// the node) and of their arrival times here (end to end). p50, p99 and the worst case of each.
// For comparison it also measures the same jitter of a bare sleep loop in this program (no ROS,
// same scheduling class): the floor the platform sets for any 100 Hz loop.
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <pthread.h>
#include <sched.h>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Percentiles {
  double p50, p99, max;
  std::size_t n;
};

Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {NAN, NAN, NAN, 0};
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
  return {at(0.5), at(0.99), v.back(), v.size()};
}

class Bench {
 public:
  explicit Bench(ros::NodeHandle& nh) {
    sub_ = nh.subscribe("joint_targets", 100, &Bench::onJoints, this, ros::TransportHints().tcpNoDelay());
    pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  }

  void onJoints(const sensor_msgs::JointState::ConstPtr& m) {
    const Clock::time_point now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (yaw_index_[0] < 0) {
      for (std::size_t i = 0; i < m->name.size(); ++i) {
        if (m->name[i] == "right_hip_yaw") yaw_index_[0] = static_cast<int>(i);
        if (m->name[i] == "left_hip_yaw") yaw_index_[1] = static_cast<int>(i);
      }
      if (yaw_index_[0] < 0 || yaw_index_[1] < 0) {
        ROS_FATAL("bench_node: joint_targets has no right_hip_yaw / left_hip_yaw");
        ros::shutdown();
        return;
      }
    }
    if (recording_) {
      stamps_.push_back(m->header.stamp.toSec());
      arrivals_.push_back(now);
    }
    ++messages_;
    yaw_zero_ = m->position[yaw_index_[0]] == 0.0 && m->position[yaw_index_[1]] == 0.0;
    if (pending_ && !yaw_zero_) {
      latencies_.push_back(ms(now - sent_));
      pending_ = false;
    }
  }

  /// Sends a turning command and records its send time.
  void send(double wz) {
    geometry_msgs::Twist t;
    t.angular.z = wz;
    std::lock_guard<std::mutex> lock(mutex_);
    if (wz != 0.0) {
      pending_ = true;
      sent_ = Clock::now();
    }
    pub_.publish(t);  // inside the lock: the reply cannot be seen before sent_ is set
  }

  template <class F>
  bool waitFor(F cond, double timeout) {
    const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
    while (ros::ok() && Clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (cond()) return true;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return false;
  }

  ros::Subscriber sub_;
  ros::Publisher pub_;
  std::mutex mutex_;
  int yaw_index_[2] = {-1, -1};
  bool recording_ = false, pending_ = false, yaw_zero_ = false;
  std::uint64_t messages_ = 0;
  Clock::time_point sent_;
  std::vector<double> latencies_, stamps_;
  std::vector<Clock::time_point> arrivals_;
};

/// The platform's own floor: |interval - period| of a bare absolute-deadline sleep loop in this
/// thread (no ROS), `n` ticks at `rate` [ms].
std::vector<double> baselineJitter(double rate, int n) {
  std::vector<double> out;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  Clock::time_point next = Clock::now() + period, last = Clock::now();
  for (int i = 0; i < n; ++i, next += period) {
    std::this_thread::sleep_until(next);
    const Clock::time_point now = Clock::now();
    if (i > 0) out.push_back(std::fabs(ms(now - last) - 1e3 / rate));
    last = now;
  }
  return out;
}

void usage() {
  std::fprintf(stderr, "usage: bench_node [--samples N] [--rate HZ] [--node NAME] [--realtime-priority P]\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_node");
  int samples = 500, priority = 0;
  double rate = 100.0;
  std::string node = "/gait_node";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--samples" && i + 1 < argc) samples = std::atoi(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) rate = std::atof(argv[++i]);
    else if (a == "--node" && i + 1 < argc) node = argv[++i];
    else if (a == "--realtime-priority" && i + 1 < argc) priority = std::atoi(argv[++i]);
    else usage();
  }
  if (samples < 1 || !(rate > 0.0)) usage();
  if (priority > 0) {  // all threads of this process (roscpp's too) at SCHED_FIFO, set before they start
    sched_param sp{};
    sp.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) std::fprintf(stderr, "bench_node: SCHED_FIFO %d refused: %s\n", priority, std::strerror(rc));
  }
  ros::NodeHandle nh;
  Bench b(nh);
  ros::AsyncSpinner spinner(1);
  spinner.start();

  if (!b.waitFor([&] { return b.messages_ > 10 && b.pub_.getNumSubscribers() > 0; }, 30.0)) {
    ROS_FATAL("bench_node: no joint_targets from %s (is it running?)", node.c_str());
    return 1;
  }
  ros::ServiceClient walk = nh.serviceClient<std_srvs::SetBool>(node + "/walk_in_place");
  std_srvs::SetBool srv;
  srv.request.data = true;
  if (!walk.waitForExistence(ros::Duration(10.0)) || !walk.call(srv)) {
    ROS_FATAL("bench_node: cannot call %s/walk_in_place", node.c_str());
    return 1;
  }
  ros::Duration(1.0).sleep();  // into the full pattern
  if (!b.waitFor([&] { return b.yaw_zero_; }, 5.0)) {
    ROS_FATAL("bench_node: hip yaw targets not 0 while stepping in place");
    return 1;
  }
  std::printf("bench_node: %d samples against %s at %.0f Hz ...\n", samples, node.c_str(), rate);
  std::fflush(stdout);
  {
    std::lock_guard<std::mutex> lock(b.mutex_);
    b.recording_ = true;
  }
  const Percentiles base = percentiles(baselineJitter(rate, 500));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> delay(0.0, 1.0 / rate);
  int timeouts = 0;
  for (int k = 0; k < samples && ros::ok(); ++k) {
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate + delay(rng)));
    b.send(0.4);  // 0.5 of ~max_velocity/phi = 0.8 rad/s
    if (!b.waitFor([&] { return !b.pending_; }, 1.0)) {
      ++timeouts;
      std::lock_guard<std::mutex> lock(b.mutex_);
      b.pending_ = false;
    }
    b.send(0.0);
    if (!b.waitFor([&] { return b.yaw_zero_; }, 2.0)) ++timeouts;
    // Two more ticks at zero, so the next command starts from rest.
    const std::uint64_t m = b.messages_;
    b.waitFor([&] { return b.messages_ >= m + 2 && b.yaw_zero_; }, 1.0);
  }
  srv.request.data = false;
  walk.call(srv);
  spinner.stop();

  const double period_ms = 1e3 / rate;
  std::vector<double> tick_jitter, arrival_jitter;
  for (std::size_t i = 1; i < b.stamps_.size(); ++i) {
    tick_jitter.push_back(std::fabs(1e3 * (b.stamps_[i] - b.stamps_[i - 1]) - period_ms));
    arrival_jitter.push_back(std::fabs(ms(b.arrivals_[i] - b.arrivals_[i - 1]) - period_ms));
  }
  const Percentiles lat = percentiles(b.latencies_);
  const Percentiles tj = percentiles(tick_jitter);
  const Percentiles aj = percentiles(arrival_jitter);
  std::printf("latency cmd_vel -> first joint_targets reflecting it [ms]: p50 %.3f  p99 %.3f  max %.3f  (n = %zu, %d timeouts)\n",
              lat.p50, lat.p99, lat.max, lat.n, timeouts);
  std::printf("tick interval jitter |dt - %.1f ms|, joint_targets stamps [ms]:  p50 %.3f  p99 %.3f  max %.3f  (n = %zu)\n",
              period_ms, tj.p50, tj.p99, tj.max, tj.n);
  std::printf("arrival interval jitter, at this subscriber [ms]:            p50 %.3f  p99 %.3f  max %.3f  (n = %zu)\n",
              aj.p50, aj.p99, aj.max, aj.n);
  std::printf("for comparison, a bare sleep loop in this program (no ROS) [ms]: p50 %.3f  p99 %.3f  max %.3f  (n = %zu)\n",
              base.p50, base.p99, base.max, base.n);
  const bool ok = lat.p99 <= period_ms + 1.0 && tj.p99 < 1.0 && timeouts == 0;
  std::printf("goal (p99 latency <= %.1f ms, p99 tick jitter < 1 ms): %s\n", period_ms + 1.0, ok ? "met" : "NOT met");
  return 0;
}
