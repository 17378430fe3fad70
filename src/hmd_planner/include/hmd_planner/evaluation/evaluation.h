#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! Goal tasks (Maze2D), Diffuser's protocol: plan once at t = 0, follow the dense plan open loop
//! with the PD rule a = (wp_xy - xy) + (wp_v - v), wp = plan[t + 1] (the last state with zero
//! velocity once the plan is used up), for the scene's episode length; return = steps within
//! 0.5 of the goal.
//! Return tasks (locomotion), Diffuser's protocol: from the scene's seeded reset, plan for
//! return every step and act through the plan's first action (or the inverse-dynamics head)
//! until the scene terminates the episode or its time limit; score = the normalised return.
struct EvalConfig {
  //! Empty: the scene's first task. Maze2D single: fixed goal, random start; multi: random both;
  //! locomotion: return.
  std::string task;
  //! How plans become actions. Empty: the task's default, pd for goals, actions for return.
  //! pd (goal tasks): Diffuser's PD rule on plan[t + 1]; progress (goal tasks): the same rule on
  //! the state after the plan state nearest the agent (PlanTracking::kProgress, an experiment,
  //! not the tables' protocol); actions: the plan's own actions (return tasks; the
  //! planner must plan them or carry an inverse-dynamics head); idm: a_t = IDM(observed s_t,
  //! planned s_t+1) with the planner's inverse-dynamics head (return tasks).
  std::string controller;
  int seeds = 200;
  uint64_t first_seed = 0;
  int threads = 2;
  //! The paper's restriction: the controller may head straight for the goal only within this
  //! distance of it; elsewhere it must follow the plan.
  double free_radius = 0.5;
  int candidates = 0;  //!< 0: the planner's default (1 = the paper's protocol)
  std::string sampler;
  int steps = 0;
  double eta = -1.0;  //!< < 0: the planner's default
  //! Closed loop: every `replan_every` steps (0: never, the paper's protocol) a new plan from the
  //! current state in replanning mode (first window of each level), denoised with `replan_steps`
  //! DDIM steps (0: `steps`). Must not exceed the dense first window, or the agent would idle.
  //! A planner that sizes its plans (HM-Diffuser) keeps the first plan's route and replans to
  //! its state `replan_lookahead` steps ahead (RouteKeeper; 26 = one dense window of the
  //! shipped layout).
  //! -1: the task's default, 0 (open loop) for goals and 1 (every step) for return.
  int replan_every = -1;
  int replan_steps = 0;
  int replan_lookahead = 26;
  //! > 0: warm-start every replan from the plan being followed, this share of the schedule run
  //! again (ReplanSchedule::warm_start_noise); needs replanning.
  double warm_start_noise = 0.0;
};

struct EpisodeResult {
  uint64_t seed = 0;
  PlanResult plan;           //!< the plan the episode followed
  Eigen::MatrixXd executed;  //!< visited states, one row per step (start included)
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double episode_return = 0.0;
  double score = 0.0;  //!< normalised x100
  int start_level = 0;
  double plan_seconds = 0.0;
  int replans = 0;
  double replan_seconds = 0.0;  //!< mean time of one replanning decision
  double feasibility = 0.0;
  int first_arrival = -1;   //!< first step within 0.5 of the goal, -1 if never
  int steps = 0;            //!< control steps the episode ran
  bool terminated = false;  //!< ended by the scene's own rule (Hopper fell), not the time limit
  //! Return tasks: row t is the state the decision before step t planned for it (row 0 the
  //! start), beside `executed`; empty for goal tasks, whose plan is `plan`.
  Eigen::MatrixXd planned;
};

struct EvalSummary {
  std::string scene;
  std::string planner;
  std::string task;
  double mean = 0.0;
  double stderr_ = 0.0;
  double mean_plan_seconds = 0.0;
  double mean_replan_seconds = 0.0;  //!< over every replanning decision of every episode
  double success_rate = 0.0;         //!< share of episodes that reached the goal (goal tasks)
  double survival_rate = 0.0;  //!< share of episodes the scene did not terminate (return tasks)
  double mean_steps = 0.0;
  //! The config the episodes ran under, with the planner's defaults filled in (sampler, steps,
  //! eta, candidates, and replan_steps when replanning), so a results file names its protocol.
  EvalConfig protocol;
  std::vector<EpisodeResult> episodes;
};

//! The start and goal of one evaluation episode come from the scene's adapter
//! (SceneAdapter::evaluationEpisode).
using hmd_sim::EpisodeSetup;

class EpisodeJournal;

//! LibTorch's threads for each episode of `config`: one when episodes run side by side, else
//! `threads`. An episode's bits depend on it, so a journal (episode_journal.h) names it.
int episodeThreads(const EvalConfig& config);

//! Runs every seed across `threads` worker threads in this process (no ROS). With a journal
//! (episode_journal.h), seeds it holds are taken from it instead of run, and every episode that
//! runs is recorded in it as it ends; `progress` counts both.
EvalSummary evaluate(Planner& planner, const EvalConfig& config,
                     const std::function<void(int done)>& progress = {},
                     EpisodeJournal* journal = nullptr);

//! {"scene", "planner", "task", "seeds", "mean", "stderr", "scores", ...} as JSON text.
std::string toJson(const EvalSummary& summary);

//! The episode's states as CSV, one row per step from the start: `step,executed_0,..` and, where
//! the episode has them (return tasks), `planned_0,..`, the state the decision before planned for
//! that step. Shows whether the controller follows the plan, or the plan goes anywhere.
std::string toTrajectoryCsv(const EpisodeResult& episode);

//! Draws an episode through the scene's adapter (Maze2D: every plan level, coarse levels as
//! larger dots, the executed path, start and goal); writes a PNG.
void plotEpisode(const hmd_sim::SceneAdapter& scene, const EpisodeResult& episode,
                 const std::string& title, const std::string& path);

}  // namespace hmd_planner
