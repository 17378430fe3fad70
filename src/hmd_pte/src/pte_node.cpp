#include "hmd_pte/pte_node.h"

#include <hmd_msgs/PteProgress.h>

#include "hmd_pte/pte_plots.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_pte {

PteNode::PteNode(ros::NodeHandle& pnh) : pnh_(pnh) {}

template <typename T>
bool PteNode::positiveParam(const std::string& name, T& value, T min) {
  pnh_.param(name, value, value);
  if (value < min) {
    ROS_ERROR_STREAM("pte_node: parameter ~" << name << " is " << value << ", expected >= " << min);
    return false;
  }
  return true;
}

bool PteNode::init() {
  for (const auto& [name, target] : {std::pair<const char*, std::string*>{"scene", &spec_.scene},
                                     {"base", &spec_.base_bag},
                                     {"models", &spec_.models_dir},
                                     {"out", &spec_.out_dir}}) {
    if (!pnh_.getParam(name, *target) || target->empty()) {
      ROS_ERROR_STREAM("pte_node: parameter ~"
                       << name << " is required (a "
                       << (std::string(name) == "scene" ? "scene name" : "path") << ")");
      return false;
    }
  }
  PteConfig& c = spec_.config;
  std::string strategy = "linear";
  pnh_.param<std::string>("strategy", strategy, strategy);
  int seed = 0;
  int stitches = static_cast<int>(c.stitches);
  int transitions = 0;
  bool ok = positiveParam("rounds", c.rounds, 1) && positiveParam("stitches", stitches, 0) &&
            positiveParam("transitions", transitions, 0) && positiveParam("seed", seed, 0) &&
            positiveParam("threads", c.threads, 1) &&
            positiveParam("candidates", c.stitch.candidates, 0) &&
            positiveParam("max_prefix", c.stitch.max_prefix, 0) &&
            positiveParam("source_context", c.stitch.source_context, 1) &&
            positiveParam("min_bridge_index", c.stitch.min_bridge_index, 1) &&
            positiveParam("steps", c.stitch.steps, 1) &&
            positiveParam("batch", c.stitch.batch, 1) &&
            positiveParam("delta", c.stitch.delta, 1e-9) &&
            positiveParam("max_step", c.stitch.max_step, 0.0) &&
            positiveParam("smooth_iterations", c.stitch.smooth_iterations, 0);
  if (!ok) return false;
  pnh_.param<std::string>("sampler", c.stitch.sampler, c.stitch.sampler);
  pnh_.param("plots", plots_, plots_);
  pnh_.param("normalize_reach", c.stitch.normalize_reach, c.stitch.normalize_reach);
  pnh_.param("clip_to_observation_bounds", c.stitch.clip_to_observation_bounds,
             c.stitch.clip_to_observation_bounds);
  pnh_.param("clip_to_state_box", c.stitch.clip_to_state_box, c.stitch.clip_to_state_box);
  pnh_.param("check_end_states", c.stitch.check_end_states, c.stitch.check_end_states);
  // A transition budget replaces the stitch budget.
  c.stitches = transitions > 0 ? 0 : stitches;
  c.transitions = transitions;
  c.seed = static_cast<uint64_t>(seed);
  try {
    c.strategy = parseStrategy(strategy);
    c.validate();
    hmd_sim::makeSceneAdapter(spec_.scene);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("pte_node: " << e.what());
    return false;
  }
  progress_pub_ = pnh_.advertise<hmd_msgs::PteProgress>("progress", 10, true);
  return true;
}

void PteNode::publish(const RoundProgress& progress, bool resumed, double mean_length,
                      double coverage, bool done, const std::string& message) {
  hmd_msgs::PteProgress msg;
  msg.header.stamp = ros::Time::now();
  msg.strategy = toString(spec_.config.strategy);
  msg.round = static_cast<uint32_t>(progress.round);
  msg.rounds = static_cast<uint32_t>(spec_.config.rounds);
  msg.resumed = resumed;
  msg.accepted = static_cast<uint64_t>(progress.accepted);
  msg.attempted = static_cast<uint64_t>(progress.attempted);
  msg.transitions = static_cast<uint64_t>(progress.transitions);
  msg.target = static_cast<uint64_t>(progress.target);
  msg.budget_is_transitions = progress.budget_is_transitions;
  const double done_units = static_cast<double>(
      progress.budget_is_transitions ? progress.transitions : progress.accepted);
  msg.stitches_per_second =
      progress.seconds > 0.0 ? static_cast<double>(progress.accepted) / progress.seconds : 0.0;
  msg.eta_seconds =
      done_units > 0.0
          ? progress.seconds * (static_cast<double>(progress.target) - done_units) / done_units
          : 0.0;
  msg.mean_length = mean_length;
  msg.coverage = coverage;
  msg.done = done;
  msg.message = message;
  progress_pub_.publish(msg);
}

int PteNode::run() {
  bool resumed = false;
  RoundProgress last;
  PteRunEvents events;
  events.round_started = [&](int round, bool was_resumed) {
    resumed = was_resumed;
    last = {};
    last.round = round;
    ROS_INFO_STREAM("pte_node: round " << round << (was_resumed ? " complete on disk" : ""));
  };
  events.progress = [&](const RoundProgress& p) {
    last = p;
    publish(p, false, 0.0, 0.0, false, "");
  };
  events.round_finished = [&](const RoundStats& stats) {
    last.round = stats.round;
    last.accepted = stats.dataset.trajectories;
    last.transitions = stats.dataset.transitions;
    last.attempted = stats.counts.attempted;
    const std::string report = formatRoundStats(stats);
    ROS_INFO_STREAM("pte_node: " << report);
    publish(last, resumed, stats.dataset.mean_length, stats.dataset.coverage, false, report);
  };
  try {
    const auto rounds = runPte(spec_, events);
    if (plots_) {
      plotRun(spec_.out_dir, spec_.base_bag, *hmd_sim::makeSceneAdapter(spec_.scene),
              toString(spec_.config.strategy));
    }
    const RoundStats& final_round = rounds.back();
    publish(last, resumed, final_round.dataset.mean_length, final_round.dataset.coverage, true,
            "done: " + formatRoundStats(final_round));
    ROS_INFO_STREAM("pte_node: done, rounds in " << spec_.out_dir);
    return 0;
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("pte_node: " << e.what());
    publish(last, false, 0.0, 0.0, true, std::string("failed: ") + e.what());
    return 1;
  }
}

}  // namespace hmd_pte
