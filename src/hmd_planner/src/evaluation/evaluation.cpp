#include "hmd_planner/evaluation/evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "hmd_planner/control/action_controllers.h"
#include "hmd_planner/control/closed_loop.h"
#include "hmd_planner/evaluation/episode_journal.h"

namespace hmd_planner {

namespace {

bool isReturnTask(const Planner& planner) { return !planner.scene().hasGoal(); }

// The config with the task's and the planner's defaults filled in, validated before any episode
// runs.
EvalConfig resolveProtocol(const Planner& planner, const EvalConfig& config) {
  EvalConfig resolved = config;
  const hmd_sim::SceneAdapter& scene = planner.scene();
  if (resolved.task.empty()) resolved.task = scene.evaluationTasks().front();
  scene.evaluationEpisode(resolved.task, config.first_seed);  // validates the task
  const bool for_return = isReturnTask(planner);
  if (resolved.controller.empty()) resolved.controller = for_return ? "actions" : "pd";
  if (resolved.replan_every < 0) resolved.replan_every = for_return ? 1 : 0;
  if (for_return) {
    if (!planner.maximisesReturn()) {
      throw std::invalid_argument("planner: this " + planner.kind() +
                                  " planner has no value head, so it cannot plan for task '" +
                                  resolved.task + "' (planner.yaml field 'value')");
    }
    if (resolved.controller != "actions" && resolved.controller != "idm") {
      throw std::invalid_argument("controller: '" + resolved.controller + "' for task '" +
                                  resolved.task + "', expected actions or idm");
    }
    if (resolved.controller == "idm" && planner.inverseDynamics() == nullptr) {
      throw std::invalid_argument(
          "controller: idm needs the planner's inverse-dynamics head (planner.yaml field "
          "'inverse_dynamics')");
    }
    if (resolved.replan_every == 0) {
      throw std::invalid_argument("replan_every: 0 would follow one short plan for task '" +
                                  resolved.task + "'; expected at least 1");
    }
  } else if (resolved.controller != "pd" && resolved.controller != "progress" &&
             resolved.controller != "actions") {
    throw std::invalid_argument("controller: '" + resolved.controller + "' for task '" +
                                resolved.task + "', expected pd, progress or actions");
  }
  PlanRequest request;
  request.sampler = config.sampler;
  request.steps = config.steps;
  request.eta = config.eta;
  request.candidates = config.candidates;
  const SamplerSettings settings = planner.resolveSettings(request);
  resolved.sampler = settings.sampler;
  resolved.steps = settings.steps;
  resolved.eta = settings.eta;
  resolved.candidates = planner.resolveCandidates(request);
  if (resolved.replan_every > 0 && resolved.replan_steps == 0) {
    resolved.replan_steps = resolved.steps;
  }
  if (resolved.warm_start_noise > 0.0 && resolved.replan_every == 0) {
    throw std::invalid_argument(
        "warm_start_noise: warm starts apply to replans, set replan_every >= 1");
  }
  return resolved;
}

PlanRequest firstRequest(const EvalConfig& config, const EpisodeSetup& setup, uint64_t seed) {
  PlanRequest request;
  request.start = setup.start;
  request.goal = setup.goal;
  request.seed = seed;
  request.sampler = config.sampler;
  request.steps = config.steps;
  request.eta = config.eta;
  request.candidates = config.candidates;
  return request;
}

ClosedLoop makeLoop(Planner& planner, const EvalConfig& config,
                    std::unique_ptr<Controller> controller) {
  const ReplanSchedule schedule{config.replan_every, config.replan_steps, config.replan_lookahead,
                                config.warm_start_noise};
  return ClosedLoop([&planner](const PlanRequest& r) { return planner.plan(r); },
                    planner.sceneAdapter(), schedule, std::move(controller));
}

// What every episode records of its first plan.
EpisodeResult startResult(uint64_t seed, const PlanResult& plan) {
  EpisodeResult result;
  result.seed = seed;
  result.start_level = plan.start_level;
  result.plan_seconds = plan.seconds;
  result.feasibility = plan.feasibility;
  return result;
}

// The loop's replanning totals, the score and the first plan, once the episode has run.
void finishResult(const Planner& planner, const ClosedLoop& loop, EpisodeResult& result) {
  result.replans = loop.replans();
  result.replan_seconds = loop.replanSeconds();
  if (result.replans > 0) result.replan_seconds /= result.replans;
  result.score = planner.scene().referenceScores().normalize(result.episode_return);
  result.plan = loop.firstPlan();
}

EpisodeResult runGoalEpisode(Planner& planner, const EvalConfig& config, uint64_t seed) {
  const EpisodeSetup setup = planner.scene().evaluationEpisode(config.task, seed);
  const std::unique_ptr<hmd_sim::MujocoEnv> scene_env = planner.scene().makeEnv();
  hmd_sim::Env& env = *scene_env;
  env.reset(hmd_sim::ResetRequest{seed, setup.start, setup.goal});
  const Eigen::Vector2d goal = setup.goal.head<2>();
  std::unique_ptr<Controller> controller;
  if (config.controller == "actions") {
    controller = std::make_unique<PlannedActionController>(goal, config.free_radius);
  } else if (config.controller == "progress") {
    controller = std::make_unique<PdController>(goal, config.free_radius, PlanTracking::kProgress);
  } else {
    controller = std::make_unique<PdController>(goal, config.free_radius);
  }
  ClosedLoop loop = makeLoop(planner, config, std::move(controller));
  EpisodeResult result = startResult(seed, loop.begin(firstRequest(config, setup, seed)));
  result.goal = goal;
  result.executed.resize(env.episodeSteps() + 1, env.obsDim());
  result.executed.row(0) = setup.start.transpose();
  for (int t = 0; t < env.episodeSteps(); ++t) {
    const hmd_sim::StepResult step = env.step(loop.act(env.observation()));
    result.executed.row(t + 1) = step.observation.transpose();
    const double reward = step.reward;
    if (reward > 0 && result.first_arrival < 0) result.first_arrival = t + 1;
    result.episode_return += reward;
  }
  result.steps = env.episodeSteps();
  finishResult(planner, loop, result);
  return result;
}

// The scene's seeded reset is the episode's start (SceneAdapter::evaluationEpisode makes the same
// reset in an environment of its own).
EpisodeResult runReturnEpisode(Planner& planner, const EvalConfig& config, uint64_t seed) {
  const std::unique_ptr<hmd_sim::MujocoEnv> scene_env = planner.scene().makeEnv();
  hmd_sim::Env& env = *scene_env;
  // A scene with task sets (Kitchen) scores the episode on the evaluation task.
  if (!env.taskSets().empty()) env.setTaskSet(config.task);
  const EpisodeSetup setup{env.reset(hmd_sim::ResetRequest{seed, std::nullopt, std::nullopt}),
                           Eigen::VectorXd()};
  std::unique_ptr<Controller> controller;
  if (config.controller == "idm") {
    controller = std::make_unique<InverseDynamicsController>(*planner.inverseDynamics(),
                                                             env.obsDim(), env.actionBounds());
  } else {
    controller = std::make_unique<PlanActionController>(env.actionBounds());
  }
  ClosedLoop loop = makeLoop(planner, config, std::move(controller));
  PlanRequest request = firstRequest(config, setup, seed);
  request.objective = "return";
  EpisodeResult result = startResult(seed, loop.begin(request));
  const int limit = env.episodeSteps();
  result.executed.resize(limit + 1, env.obsDim());
  result.planned.resize(limit + 1, env.obsDim());
  result.executed.row(0) = setup.start.transpose();
  result.planned.row(0) = setup.start.transpose();
  int t = 0;
  while (t < limit && !env.done()) {
    const Eigen::VectorXd action = loop.act(env.observation());
    result.planned.row(t + 1) = loop.currentPlan().dense.row(loop.stepsIntoPlan());
    const hmd_sim::StepResult step = env.step(action);
    result.executed.row(t + 1) = step.observation.transpose();
    result.episode_return += step.reward;
    ++t;
  }
  result.steps = t;
  result.terminated = env.terminated();
  result.executed.conservativeResize(t + 1, Eigen::NoChange);
  result.planned.conservativeResize(t + 1, Eigen::NoChange);
  finishResult(planner, loop, result);
  return result;
}

EpisodeResult runEpisode(Planner& planner, const EvalConfig& config, uint64_t seed) {
  return isReturnTask(planner) ? runReturnEpisode(planner, config, seed)
                               : runGoalEpisode(planner, config, seed);
}

}  // namespace

int episodeThreads(const EvalConfig& config) {
  return std::min(config.threads, config.seeds) > 1 ? 1 : std::max(1, config.threads);
}

EvalSummary evaluate(Planner& planner, const EvalConfig& config,
                     const std::function<void(int)>& progress, EpisodeJournal* journal) {
  if (config.seeds < 1) throw std::invalid_argument("seeds: expected at least 1");
  if (config.replan_every < -1) {
    throw std::invalid_argument("replan_every: expected >= 0, or -1 for the task's default");
  }
  if (config.replan_steps < 0) throw std::invalid_argument("replan_steps: expected >= 0");
  if (config.replan_lookahead < 1) throw std::invalid_argument("replan_lookahead: expected >= 1");
  if (!(config.warm_start_noise >= 0.0 && config.warm_start_noise <= 1.0)) {
    throw std::invalid_argument("warm_start_noise: expected 0 (off) to 1");
  }
  EvalSummary summary;
  summary.scene = planner.scene().scene();
  summary.planner = planner.kind();
  summary.protocol = resolveProtocol(planner, config);
  summary.task = summary.protocol.task;
  const EvalConfig& protocol = summary.protocol;
  summary.episodes.resize(static_cast<size_t>(config.seeds));
  const std::map<uint64_t, EpisodeResult> no_journal;
  const std::map<uint64_t, EpisodeResult>& finished =
      journal != nullptr ? journal->finished() : no_journal;
  std::vector<int> pending;  // indices of the seeds to run
  for (int i = 0; i < config.seeds; ++i) {
    const uint64_t seed = config.first_seed + static_cast<uint64_t>(i);
    const auto kept = finished.find(seed);
    if (kept != finished.end()) {
      summary.episodes[static_cast<size_t>(i)] = kept->second;
    } else {
      pending.push_back(i);
    }
  }
  // Episodes run in parallel; each keeps LibTorch to one thread so they do not oversubscribe.
  const int previous_threads = torch::get_num_threads();
  // LibTorch's thread count follows the whole run, so an episode resumed alone runs with the
  // threads it would have had in one uninterrupted run.
  torch::set_num_threads(episodeThreads(config));
  const int pending_count = static_cast<int>(pending.size());
  const int workers = std::max(1, std::min({config.threads, config.seeds, pending_count}));
  std::atomic<int> next{0};
  std::atomic<int> done{config.seeds - pending_count};
  std::mutex mutex;
  if (progress && pending_count < config.seeds) progress(done);
  std::exception_ptr failure;
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(workers));
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      try {
        for (int k = next++; k < pending_count; k = next++) {
          const auto i = static_cast<size_t>(pending[static_cast<size_t>(k)]);
          summary.episodes[i] =
              runEpisode(planner, protocol, config.first_seed + static_cast<uint64_t>(i));
          const int done_count = ++done;
          std::lock_guard<std::mutex> lock(mutex);
          if (journal != nullptr) journal->record(summary.episodes[i]);
          if (progress) progress(done_count);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = pending_count;
      }
    });
  }
  for (auto& thread : threads) thread.join();
  torch::set_num_threads(previous_threads);
  if (failure) std::rethrow_exception(failure);
  const double n = static_cast<double>(summary.episodes.size());
  double successes = 0.0;
  int replans = 0;
  for (const auto& e : summary.episodes) {
    summary.mean += e.score / n;
    summary.mean_plan_seconds += e.plan_seconds / n;
    successes += e.first_arrival >= 0 ? 1.0 : 0.0;
    summary.survival_rate += e.terminated ? 0.0 : 1.0 / n;
    summary.mean_steps += e.steps / n;
    summary.mean_replan_seconds += e.replan_seconds * e.replans;
    replans += e.replans;
  }
  if (replans > 0) summary.mean_replan_seconds /= replans;
  summary.success_rate = successes / n;
  if (summary.episodes.size() > 1) {
    double var = 0.0;
    for (const auto& e : summary.episodes) {
      var += (e.score - summary.mean) * (e.score - summary.mean);
    }
    summary.stderr_ = std::sqrt(var / (n - 1) / n);
  }
  return summary;
}

std::string toTrajectoryCsv(const EpisodeResult& episode) {
  const Eigen::MatrixXd& executed = episode.executed;
  const bool has_plan = episode.planned.rows() > 0;
  if (has_plan &&
      (episode.planned.rows() != executed.rows() || episode.planned.cols() != executed.cols())) {
    throw std::invalid_argument(
        "episode: planned states are " + std::to_string(episode.planned.rows()) + " x " +
        std::to_string(episode.planned.cols()) + ", expected " + std::to_string(executed.rows()) +
        " x " + std::to_string(executed.cols()) + " as the executed ones");
  }
  std::vector<std::pair<const char*, const Eigen::MatrixXd*>> blocks{{"executed", &executed}};
  if (has_plan) blocks.emplace_back("planned", &episode.planned);
  std::ostringstream csv;
  csv.precision(7);
  csv << "step";
  for (const auto& [name, states] : blocks) {
    for (Eigen::Index i = 0; i < states->cols(); ++i) csv << "," << name << "_" << i;
  }
  csv << "\n";
  for (Eigen::Index t = 0; t < executed.rows(); ++t) {
    csv << t;
    for (const auto& [name, states] : blocks) {
      for (Eigen::Index i = 0; i < states->cols(); ++i) csv << "," << (*states)(t, i);
    }
    csv << "\n";
  }
  return csv.str();
}

std::string toJson(const EvalSummary& s) {
  std::ostringstream out;
  out.precision(10);
  out << "{\n  \"scene\": \"" << s.scene << "\",\n  \"planner\": \"" << s.planner
      << "\",\n  \"task\": \"" << s.task << "\",\n  \"seeds\": " << s.episodes.size()
      << ",\n  \"mean\": " << s.mean << ",\n  \"stderr\": " << s.stderr_
      << ",\n  \"success_rate\": " << s.success_rate
      << ",\n  \"survival_rate\": " << s.survival_rate << ",\n  \"mean_steps\": " << s.mean_steps
      << ",\n  \"mean_plan_seconds\": " << s.mean_plan_seconds
      << ",\n  \"mean_replan_seconds\": " << s.mean_replan_seconds;
  const EvalConfig& p = s.protocol;
  out << ",\n  \"protocol\": {\"first_seed\": " << p.first_seed << ", \"controller\": \""
      << p.controller << "\", \"sampler\": \"" << p.sampler << "\", \"steps\": " << p.steps
      << ", \"eta\": " << p.eta << ", \"candidates\": " << p.candidates
      << ", \"free_radius\": " << p.free_radius << ", \"replan_every\": " << p.replan_every
      << ", \"replan_steps\": " << p.replan_steps
      << ", \"replan_lookahead\": " << p.replan_lookahead
      << ", \"warm_start_noise\": " << p.warm_start_noise << "},\n  \"scores\": [";
  for (size_t i = 0; i < s.episodes.size(); ++i) out << (i ? ", " : "") << s.episodes[i].score;
  out << "],\n  \"episodes\": [\n";
  for (size_t i = 0; i < s.episodes.size(); ++i) {
    const auto& e = s.episodes[i];
    out << "    {\"seed\": " << e.seed << ", \"return\": " << e.episode_return
        << ", \"score\": " << e.score << ", \"start_level\": " << e.start_level
        << ", \"plan_seconds\": " << e.plan_seconds << ", \"feasibility\": " << e.feasibility
        << ", \"first_arrival\": " << e.first_arrival << ", \"steps\": " << e.steps
        << ", \"terminated\": " << (e.terminated ? "true" : "false") << "}"
        << (i + 1 < s.episodes.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
  return out.str();
}

}  // namespace hmd_planner

namespace hmd_planner {

void plotEpisode(const hmd_sim::SceneAdapter& scene, const EpisodeResult& episode,
                 const std::string& title, const std::string& path) {
  hmd_sim::EpisodePicture picture;
  if (episode.planned.rows() > 0) {
    picture.plan.push_back({1, episode.planned});
  } else {
    for (const auto& level : episode.plan.levels) {
      picture.plan.push_back({level.level, level.states});
    }
  }
  picture.executed = episode.executed;
  if (scene.hasGoal()) picture.goal = episode.goal;
  picture.title = title;
  scene.plotEpisode(picture, path);
}

}  // namespace hmd_planner
