// One Maze2D episode through the ROS stack: reset the simulator to a seeded start, send the goal
// to controller_node's go_to_goal action, show progress, then print `normalized score: <x>` and
// draw every plan level and the executed path into ~png. ~hold keeps the node (and with it a
// launch file that requires it) up for that many wall seconds afterwards, for rviz screenshots.
#include <actionlib/client/simple_action_client.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GoToGoalAction.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Plan.h>
#include <hmd_msgs/Reset.h>
#include <ros/ros.h>

#include <cstdio>
#include <mutex>

#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_sim/scene_registry.h"

namespace {

Eigen::MatrixXd rows(const std::vector<float>& flat, uint32_t dim) {
  const auto n = static_cast<Eigen::Index>(flat.size() / dim);
  Eigen::MatrixXd m(n, dim);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (uint32_t d = 0; d < dim; ++d) m(i, d) = flat[static_cast<size_t>(i) * dim + d];
  }
  return m;
}

int runDemo(ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  int seed = 0;
  std::string task;
  std::string png;
  double hold = 0.0;
  pnh.param("seed", seed, 0);
  pnh.param("hold", hold, 0.0);
  pnh.param<std::string>("task", task, "single");
  pnh.param<std::string>("png", png, "");
  ros::AsyncSpinner spinner(2);
  spinner.start();

  std::mutex mutex;
  std::vector<Eigen::Vector4d> executed;
  hmd_msgs::Plan first_plan;
  bool have_plan = false;
  ros::Subscriber plan_sub =
      nh.subscribe<hmd_msgs::Plan>("plan", 1, [&](const hmd_msgs::Plan::ConstPtr& p) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!have_plan) first_plan = *p;
        have_plan = true;
      });
  ros::Subscriber obs_sub = nh.subscribe<hmd_msgs::Observation>(
      "observation", 100, [&](const hmd_msgs::Observation::ConstPtr& o) {
        std::lock_guard<std::mutex> lock(mutex);
        executed.emplace_back(o->state[0], o->state[1], o->state[2], o->state[3]);
      });

  if (!ros::service::waitForService("get_info", ros::Duration(60)) ||
      !ros::service::waitForService("reset", ros::Duration(60)) ||
      !ros::service::waitForService("get_plan", ros::Duration(120))) {
    ROS_FATAL("maze2d_demo: sim_node or planner_node did not come up");
    return 1;
  }
  hmd_msgs::GetInfo info;
  ros::service::call("get_info", info);
  const auto scene = hmd_sim::makeSceneAdapter(info.response.scene);
  const hmd_planner::EpisodeSetup setup =
      scene->evaluationEpisode(task, static_cast<uint64_t>(seed));
  actionlib::SimpleActionClient<hmd_msgs::GoToGoalAction> client(nh, "go_to_goal", true);
  // In lockstep the simulation clock stands still until someone acts: wait in wall time.
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (!client.isServerConnected() && ros::ok() && ros::WallTime::now() < connect_deadline) {
    ros::WallDuration(0.05).sleep();
  }
  if (!client.isServerConnected()) {
    ROS_FATAL("maze2d_demo: controller_node's go_to_goal action is not available");
    return 1;
  }
  hmd_msgs::Reset reset;
  reset.request.seed = static_cast<uint64_t>(seed);
  reset.request.start.assign(setup.start.data(), setup.start.data() + 4);
  reset.request.goal = {static_cast<float>(setup.goal.x()), static_cast<float>(setup.goal.y())};
  {
    std::lock_guard<std::mutex> lock(mutex);
    executed.clear();
  }
  if (!ros::service::call("reset", reset) || !reset.response.success) {
    ROS_FATAL_STREAM("maze2d_demo: reset failed: " << reset.response.message);
    return 1;
  }
  std::printf("%s, seed %d: start (%.2f, %.2f) -> goal (%.2f, %.2f), %u steps\n",
              info.response.scene.c_str(), seed, setup.start[0], setup.start[1], setup.goal.x(),
              setup.goal.y(), info.response.episode_steps);
  hmd_msgs::GoToGoalGoal goal;
  goal.goal = reset.request.goal;
  goal.seed = static_cast<uint64_t>(seed);
  goal.level = -1;
  const ros::WallTime started = ros::WallTime::now();
  client.sendGoal(goal, {}, {}, [&](const hmd_msgs::GoToGoalFeedbackConstPtr& f) {
    if (f->step % 100 == 0 || f->step == info.response.episode_steps) {
      const double elapsed = (ros::WallTime::now() - started).toSec();
      const double rate = elapsed > 0 ? f->step / elapsed : 0.0;
      std::printf("step %u/%u  distance to goal %.2f  plan level %d  %.0f steps/s  ETA %.1f s\n",
                  f->step, info.response.episode_steps, f->distance, f->plan_level, rate,
                  rate > 0 ? (info.response.episode_steps - f->step) / rate : 0.0);
    }
  });
  while (ros::ok() && !client.getState().isDone()) ros::WallDuration(0.01).sleep();
  const auto result = client.getResult();
  // The episode always runs its full length; the return counts the steps spent at the goal.
  std::printf("%s: %u steps, final distance %.2f, return %.0f (steps at the goal)\n",
              result->message.c_str(), result->steps, result->final_distance, result->total_reward);
  std::printf("normalized score: %.1f\n", scene->referenceScores().normalize(result->total_reward));
  if (!png.empty()) {
    std::lock_guard<std::mutex> lock(mutex);
    hmd_planner::EpisodeResult episode;
    episode.goal = setup.goal;
    episode.executed.resize(static_cast<Eigen::Index>(executed.size()), 4);
    for (size_t i = 0; i < executed.size(); ++i) {
      episode.executed.row(static_cast<Eigen::Index>(i)) = executed[i].transpose();
    }
    for (const auto& level : first_plan.levels) {
      episode.plan.levels.push_back({static_cast<int>(level.level), static_cast<int>(level.stride),
                                     rows(level.states, level.state_dim)});
    }
    char title[160];
    std::snprintf(title, sizeof(title), "%s %s seed %d: score %.1f (grey = executed)",
                  first_plan.planner.c_str(), scene->scene().c_str(), seed,
                  scene->referenceScores().normalize(result->total_reward));
    hmd_planner::plotEpisode(*scene, episode, title, png);
    std::printf("plan levels drawn to %s\n", png.c_str());
  }
  if (hold > 0.0) {
    std::printf("holding for %.0f s\n", hold);
    ros::WallDuration(hold).sleep();
  }
  ros::shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "maze2d_demo");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  // An unknown scene or task, or a PNG path that cannot be written, ends the demo with its
  // message instead of std::terminate.
  try {
    return runDemo(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("maze2d_demo: " << e.what());
    return 1;
  }
}
