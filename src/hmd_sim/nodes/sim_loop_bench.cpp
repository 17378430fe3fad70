// Measures the closed-loop rate of a sim_node in lockstep mode: publish an action, wait for the
// observation it produced, repeat. Prints `sim_node_closed_loop_hz: <x>` and the round-trip
// latency, then exits 0; exits 1 if the simulator does not answer.
#include <hmd_msgs/Action.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Reset.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <vector>

#include "hmd_sim/ros/topic_links.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::chrono::seconds kReplyTimeout{5};
constexpr std::chrono::seconds kConnectTimeout{30};

//! Remembers the newest observation and wakes the benchmark loop when one arrives.
class ObservationWaiter {
 public:
  void onObservation(const hmd_msgs::Observation::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      received_ = true;
      episode_ = msg->episode;
      step_ = msg->step;
    }
    cv_.notify_all();
  }

  //! Waits for an observation of `episode` at `step` or later. The reset's own observation may
  //! arrive after the reset call returns, so older ones must not count as replies.
  bool waitFor(uint64_t episode, uint64_t step, Clock::duration timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout,
                        [&] { return received_ && episode_ == episode && step_ >= step; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool received_ = false;
  uint64_t episode_ = 0;
  uint64_t step_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_loop_bench");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const int steps = pnh.param("steps", 5000);
  if (steps <= 0) {
    ROS_FATAL("sim_loop_bench: ~steps must be positive, got %d", steps);
    return 1;
  }

  ObservationWaiter waiter;
  // Without TCP_NODELAY, Nagle's algorithm delays each small message and the loop measures it.
  ros::Subscriber sub = nh.subscribe("observation", 100, &ObservationWaiter::onObservation, &waiter,
                                     ros::TransportHints().tcpNoDelay());
  ros::Publisher pub = nh.advertise<hmd_msgs::Action>("action", 100);
  ros::AsyncSpinner spinner(1);
  spinner.start();

  if (!ros::service::waitForService("reset", ros::Duration(kConnectTimeout.count()))) {
    ROS_FATAL("sim_loop_bench: no reset service after %lld s; is sim_node running?",
              static_cast<long long>(kConnectTimeout.count()));
    return 1;
  }
  if (!hmd_sim::waitForTopicLinks(
          [&] { return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; },
          static_cast<double>(kConnectTimeout.count()))) {
    ROS_FATAL("sim_loop_bench: sim_node never connected to action/observation");
    return 1;
  }
  hmd_msgs::Reset reset;
  if (!ros::service::call("reset", reset) || !reset.response.success) {
    ROS_FATAL("sim_loop_bench: reset failed: %s", reset.response.message.c_str());
    return 1;
  }
  const uint64_t episode = reset.response.observation.episode;

  std::vector<double> latencies_us;
  latencies_us.reserve(static_cast<size_t>(steps));
  hmd_msgs::Action action;
  action.data.resize(2);
  const Clock::time_point start = Clock::now();
  for (int i = 0; i < steps && ros::ok(); ++i) {
    // A slowly turning push keeps the agent moving instead of pinning it against one wall.
    action.data[0] = static_cast<float>(std::cos(0.01 * i));
    action.data[1] = static_cast<float>(std::sin(0.01 * i));
    const Clock::time_point sent = Clock::now();
    pub.publish(action);
    if (!waiter.waitFor(episode, static_cast<uint64_t>(i) + 1, kReplyTimeout)) {
      ROS_FATAL(
          "sim_loop_bench: no observation for action %d within %lld s; is sim_node in "
          "lockstep mode?",
          i, static_cast<long long>(kReplyTimeout.count()));
      return 1;
    }
    latencies_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
  }
  if (latencies_us.size() != static_cast<size_t>(steps)) return 1;
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::sort(latencies_us.begin(), latencies_us.end());
  const double mean_us =
      std::accumulate(latencies_us.begin(), latencies_us.end(), 0.0) / latencies_us.size();
  const size_t p99_index =
      static_cast<size_t>(std::ceil(0.99 * static_cast<double>(latencies_us.size()))) - 1;
  std::printf("sim_node_closed_loop_hz: %.1f\n", steps / elapsed_s);
  std::printf("round_trip_mean_us: %.1f\n", mean_us);
  std::printf("round_trip_p99_us: %.1f\n", latencies_us[p99_index]);
  std::fflush(stdout);
  return 0;
}
