// Drives a sim_node with no controller: answers every observation with a zero or uniform random
// action, starting from a reset to ~seed and resetting (next seed) when an episode ends, so that
// rviz shows a scene moving.
// Private parameters: ~kind (random | zero), ~seed (0).
#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Reset.h>
#include <ros/ros.h>

#include <mutex>
#include <random>
#include <string>

#include "hmd_sim/ros/topic_links.h"

namespace {

class ActionDriver {
 public:
  explicit ActionDriver(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh) {
    kind_ = pnh.param<std::string>("kind", "random");
    seed_ = static_cast<uint64_t>(pnh.param("seed", 0));
    rng_.seed(seed_);
  }

  bool init() {
    if (kind_ != "random" && kind_ != "zero") {
      ROS_FATAL("action_driver: ~kind must be 'random' or 'zero', got '%s'", kind_.c_str());
      return false;
    }
    if (!ros::service::waitForService("get_info", ros::Duration(30.0))) {
      ROS_FATAL("action_driver: no get_info service after 30 s: is sim_node running?");
      return false;
    }
    hmd_msgs::GetInfo info;
    if (!ros::service::call("get_info", info)) {
      ROS_FATAL("action_driver: get_info failed");
      return false;
    }
    low_ = info.response.action_low;
    high_ = info.response.action_high;
    reset_ = nh_.serviceClient<hmd_msgs::Reset>("reset");
    action_pub_ = nh_.advertise<hmd_msgs::Action>("action", 10);
    observation_sub_ = nh_.subscribe("observation", 10, &ActionDriver::onObservation, this,
                                     ros::TransportHints().tcpNoDelay());
    // In lockstep the scene moves only when an observation is answered: with both links up, start
    // an episode so that its first observation reaches this node.
    if (!hmd_sim::waitForTopicLinks(
            [this] {
              return action_pub_.getNumSubscribers() > 0 && observation_sub_.getNumPublishers() > 0;
            },
            30.0)) {
      ROS_FATAL("action_driver: no link with sim_node's 'action' and 'observation' after 30 s");
      return false;
    }
    hmd_msgs::Reset reset;
    reset.request.seed = seed_;
    if (!reset_.call(reset) || !reset.response.success) {
      ROS_FATAL("action_driver: reset failed: %s", reset.response.message.c_str());
      return false;
    }
    ROS_INFO("action_driver: %s actions of %zu dims", kind_.c_str(), low_.size());
    return true;
  }

 private:
  void onObservation(const hmd_msgs::Observation::ConstPtr& observation) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (observation->done) {
      hmd_msgs::Reset reset;
      reset.request.seed = ++seed_;
      if (!reset_.call(reset) || !reset.response.success) {
        ROS_WARN_THROTTLE(1.0, "action_driver: reset failed: %s", reset.response.message.c_str());
      }
      return;
    }
    hmd_msgs::Action action;
    action.data.resize(low_.size(), 0.0F);
    if (kind_ == "random") {
      for (size_t i = 0; i < low_.size(); ++i) {
        action.data[i] = std::uniform_real_distribution<float>(low_[i], high_[i])(rng_);
      }
    }
    action_pub_.publish(action);
  }

  ros::NodeHandle nh_;
  std::string kind_;
  uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  std::vector<float> low_, high_;
  ros::ServiceClient reset_;
  ros::Publisher action_pub_;
  ros::Subscriber observation_sub_;
  std::mutex mutex_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "action_driver");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ActionDriver driver(nh, pnh);
  if (!driver.init()) return 1;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
