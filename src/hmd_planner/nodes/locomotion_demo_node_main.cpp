// One return-maximising episode (Hopper, Walker2d, Kitchen) through the ROS stack: send the seed
// to controller_node's run_episode action, print progress every 100 steps, the subtasks done
// (Kitchen), then `normalized score: <x>`. ~hold keeps the node (and with it a launch file that
// requires it) up for that many wall seconds afterwards, for rviz screenshots. Exits 1 when the
// episode is refused or aborted, saying why.
#include <actionlib/client/simple_action_client.h>
#include <hmd_msgs/RunEpisodeAction.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>

namespace {

// Kitchen's episode info names each subtask of the task set as done_<subtask>, 1 when the
// return counted it; other scenes have none and print nothing.
void printSubtasksDone(const hmd_msgs::RunEpisodeResult& result) {
  const std::string prefix = "done_";
  std::string done;
  int in_set = 0;
  int done_count = 0;
  for (size_t i = 0; i < result.info_keys.size() && i < result.info_values.size(); ++i) {
    const std::string& key = result.info_keys[i];
    if (key.rfind(prefix, 0) != 0) continue;
    ++in_set;
    if (result.info_values[i] < 0.5) continue;
    ++done_count;
    done += (done.empty() ? "" : ", ") + key.substr(prefix.size());
  }
  if (in_set == 0) return;
  std::printf("subtasks done: %d of %d%s%s\n", done_count, in_set, done.empty() ? "" : ": ",
              done.c_str());
}

int runDemo(const ros::NodeHandle& pnh) {
  int seed = 0;
  int max_steps = 0;
  double hold = 0.0;
  std::string controller;
  pnh.param("seed", seed, 0);
  pnh.param("max_steps", max_steps, 0);
  pnh.param("hold", hold, 0.0);
  pnh.param<std::string>("controller", controller, "");
  if (seed < 0 || max_steps < 0 || hold < 0) {
    std::fprintf(stderr, "locomotion_demo: ~seed, ~max_steps and ~hold must be >= 0\n");
    return 1;
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  actionlib::SimpleActionClient<hmd_msgs::RunEpisodeAction> client("run_episode", true);
  if (!client.waitForServer(ros::Duration(120))) {
    std::fprintf(stderr, "locomotion_demo: no run_episode action server after 120 s\n");
    return 1;
  }
  hmd_msgs::RunEpisodeGoal goal;
  goal.seed = static_cast<uint64_t>(seed);
  goal.max_steps = static_cast<uint32_t>(max_steps);
  goal.controller = controller;
  std::printf("episode seed %d: planning for return every step (controller %s)\n", seed,
              controller.empty() ? "actions" : controller.c_str());
  client.sendGoal(goal, {}, {}, [](const hmd_msgs::RunEpisodeFeedbackConstPtr& f) {
    if (f->step % 100 == 0) {
      std::printf("step %u: return %.1f, last decision %.3f s\n", f->step, f->return_so_far,
                  f->decision_seconds);
      std::fflush(stdout);
    }
  });
  client.waitForResult();
  const auto result = client.getResult();
  if (client.getState() != actionlib::SimpleClientGoalState::SUCCEEDED) {
    std::fprintf(stderr, "locomotion_demo: run_episode %s: %s\n",
                 client.getState().toString().c_str(), result->message.c_str());
    return 1;
  }
  std::printf("%s after %u steps (%.1f decisions/s)\n",
              result->terminated ? "fell" : "episode ended", result->steps,
              result->mean_decision_seconds > 0 ? 1.0 / result->mean_decision_seconds : 0.0);
  printSubtasksDone(*result);
  std::printf("return %.1f\nnormalized score: %.1f\n", result->total_reward,
              result->normalized_score);
  std::fflush(stdout);
  if (hold > 0) ros::WallDuration(hold).sleep();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A ROS failure (a bad name, the master going away mid-episode) ends the demo with its message
  // instead of std::terminate.
  try {
    ros::init(argc, argv, "locomotion_demo");
    const ros::NodeHandle pnh("~");
    const int status = runDemo(pnh);
    ros::shutdown();
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "locomotion_demo: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "locomotion_demo: stopped by an exception of unknown type\n");
  }
  return 1;
}
