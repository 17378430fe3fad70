#pragma once

#include <ros/ros.h>

#include <string>

#include "hmd_pte/pte_run.h"

namespace hmd_pte {

//! ROS face of runPte: private parameters map onto PteRunSpec (the same names as the CLI flags,
//! with underscores), progress goes out on ~progress (hmd_msgs/PteProgress, latched) after every
//! batch and round. The node runs the rounds once and then exits.
class PteNode {
 public:
  explicit PteNode(ros::NodeHandle& pnh);
  //! Reads and checks the parameters; false (with the reason logged) when one is wrong.
  bool init();
  //! Runs every round; returns the process exit code (0 done, 1 failed).
  int run();

 private:
  template <typename T>
  bool positiveParam(const std::string& name, T& value, T min);
  void publish(const RoundProgress& progress, bool resumed, double mean_length, double coverage,
               bool done, const std::string& message);

  ros::NodeHandle pnh_;
  ros::Publisher progress_pub_;
  PteRunSpec spec_;
  bool plots_ = true;
};

}  // namespace hmd_pte
