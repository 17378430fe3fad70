#pragma once

#include <gtest/gtest.h>
#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/Reset.h>
#include <hmd_msgs/SetState.h>
#include <ros/ros.h>

#include <chrono>
#include <functional>
#include <thread>
#include <vector>

//! The test's side of sim_node's action topic and services, shared by the rostests of every
//! scene; each test adds the subscriptions it checks.
class SimNodeClient {
 public:
  SimNodeClient()
      : action_pub_(nh_.advertise<hmd_msgs::Action>("action", 100)),
        reset_(nh_.serviceClient<hmd_msgs::Reset>("reset")),
        set_state_(nh_.serviceClient<hmd_msgs::SetState>("set_state")),
        get_info_(nh_.serviceClient<hmd_msgs::GetInfo>("get_info")) {}

  //! Waits (30 s at most) for the services, for the node to subscribe to actions and for
  //! `topics_connected` (the test's own subscriptions) to hold.
  bool connect(const std::function<bool()>& topics_connected) {
    using namespace std::chrono_literals;
    for (const char* service : {"reset", "set_state", "get_info"}) {
      if (!ros::service::waitForService(service, ros::Duration(30.0))) return false;
    }
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (action_pub_.getNumSubscribers() == 0 || !topics_connected()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(10ms);
    }
    return true;
  }

  void act(const std::vector<float>& data) {
    hmd_msgs::Action action;
    action.data = data;
    action_pub_.publish(action);
  }

  hmd_msgs::Reset::Response reset(const std::vector<float>& start = {},
                                  const std::vector<float>& goal = {}, uint64_t seed = 0) {
    hmd_msgs::Reset srv;
    srv.request.seed = seed;
    srv.request.start = start;
    srv.request.goal = goal;
    EXPECT_TRUE(reset_.call(srv));
    return srv.response;
  }

  hmd_msgs::SetState::Response setState(const std::vector<float>& state) {
    hmd_msgs::SetState srv;
    srv.request.state = state;
    EXPECT_TRUE(set_state_.call(srv));
    return srv.response;
  }

  hmd_msgs::GetInfo::Response info() {
    hmd_msgs::GetInfo srv;
    EXPECT_TRUE(get_info_.call(srv));
    return srv.response;
  }

 protected:
  ros::NodeHandle nh_;

 private:
  ros::Publisher action_pub_;
  ros::ServiceClient reset_;
  ros::ServiceClient set_state_;
  ros::ServiceClient get_info_;
};
