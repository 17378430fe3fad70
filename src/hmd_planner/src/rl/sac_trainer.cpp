#include "hmd_planner/rl/sac_trainer.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>

#include "hmd_sim/line_chart.h"
#include "hmd_sim/seeding.h"

namespace hmd_planner {
namespace fs = std::filesystem;
namespace {

constexpr int64_t kLossWindow = 1000;
// Evaluation episodes start from seeds far from the training episodes'.
constexpr uint64_t kEvalSeedBase = 1000000000ULL;

uint64_t episodeSeed(uint64_t seed, int64_t episode) {
  return hmd_sim::splitMix64(seed + 0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(episode + 1));
}

template <typename Rng>
std::string rngText(const Rng& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

template <typename Rng>
void setRng(Rng& rng, const std::string& text) {
  std::istringstream in(text);
  in >> rng;
}

std::string recipeText(const SacTrainerConfig& c, const std::string& scene) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "scene" << YAML::Value << scene << YAML::Key
      << "total_steps" << YAML::Value << c.total_steps << YAML::Key << "random_steps" << YAML::Value
      << c.random_steps << YAML::Key << "batch" << YAML::Value << c.batch << YAML::Key
      << "buffer_capacity" << YAML::Value << c.buffer_capacity << YAML::Key << "eval_every"
      << YAML::Value << c.eval_every << YAML::Key << "eval_episodes" << YAML::Value
      << c.eval_episodes << YAML::Key << "checkpoint_every" << YAML::Value << c.checkpoint_every
      << YAML::Key << "seed" << YAML::Value << c.seed << YAML::Key << "hidden" << YAML::Value
      << c.hyper.hidden << YAML::Key << "learning_rate" << YAML::Value << c.hyper.learning_rate
      << YAML::Key << "discount" << YAML::Value << c.hyper.discount << YAML::Key << "polyak"
      << YAML::Value << c.hyper.polyak << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

torch::Tensor rows(const std::vector<float>& values, int count, int width) {
  return torch::from_blob(const_cast<float*>(values.data()), {count, width}, torch::kFloat32)
      .clone();
}

// Redraws DIR/learning-curve.png from every row of DIR/eval.csv (so a resumed run's curve starts
// at step 0).
void plotLearningCurve(const fs::path& dir, const std::string& scene, int episodes) {
  std::ifstream in(dir / "eval.csv");
  std::string line;
  std::getline(in, line);  // header
  hmd_sim::LineChart::Series score{
      "deterministic policy, mean of " + std::to_string(episodes) + " episodes",
      {},
      cv::Scalar(200, 120, 40),
      false};
  while (std::getline(in, line)) {
    std::vector<double> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(std::stod(field));
    if (fields.size() >= 5) score.points.emplace_back(fields[0] / 1000.0, fields[4]);
  }
  if (score.points.empty()) return;
  hmd_sim::LineChart chart("SAC on " + scene + ": evaluation return", "environment steps (x1000)",
                           "normalized return");
  chart.add(score);
  cv::Mat image(480, 720, CV_8UC3, cv::Scalar(255, 255, 255));
  chart.draw(image, cv::Rect(0, 0, image.cols, image.rows));
  hmd_sim::savePng(image, (dir / "learning-curve.png").string());
}

}  // namespace

SacTrainer::SacTrainer(EnvFactory make_env, const SacTrainerConfig& config, std::string out_dir)
    : make_env_(std::move(make_env)),
      config_(config),
      out_dir_(std::move(out_dir)),
      env_(make_env_()),
      eval_env_(make_env_()),
      agent_(
          std::make_unique<SacAgent>(env_->obsDim(), env_->actionDim(), config.hyper, config.seed)),
      buffer_(config.buffer_capacity, env_->obsDim(), env_->actionDim(), env_->stateDim()),
      sample_rng_(episodeSeed(config.seed, -2)),
      action_rng_(episodeSeed(config.seed, -3)),
      last_eval_return_(std::numeric_limits<double>::quiet_NaN()) {
  if (config.total_steps <= 0 || config.batch <= 0 || config.eval_every <= 0 ||
      config.eval_episodes <= 0 || config.checkpoint_every <= 0 || config.random_steps < 0) {
    throw std::invalid_argument(
        "SAC: total_steps, batch, eval_every, eval_episodes and checkpoint_every must be "
        "positive and random_steps >= 0");
  }
  fs::create_directories(fs::path(out_dir_) / "actors");
  const std::string recipe = recipeText(config_, env_->name());
  const fs::path run_file = fs::path(out_dir_) / "run.yaml";
  if (fs::exists(run_file)) {
    std::ifstream in(run_file);
    const std::string existing((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
    if (existing != recipe) {
      throw std::invalid_argument(run_file.string() +
                                  " holds another recipe: resume with the same flags, or give "
                                  "another --out\n--- there:\n" +
                                  existing + "--- asked:\n" + recipe);
    }
  } else {
    std::ofstream(run_file) << recipe;
  }
  next_checkpoint_ = config_.checkpoint_every;
  if (!resume()) startEpisode();
}

void SacTrainer::startEpisode() {
  observation_ = env_->reset(
      hmd_sim::ResetRequest{episodeSeed(config_.seed, episodes_), std::nullopt, std::nullopt});
  episode_return_ = 0.0;
  episode_length_ = 0;
}

double SacTrainer::evaluate(int episodes, double* stderr_out) {
  std::vector<double> returns;
  for (int k = 0; k < episodes; ++k) {
    Eigen::VectorXd obs = eval_env_->reset(
        hmd_sim::ResetRequest{kEvalSeedBase + static_cast<uint64_t>(k), std::nullopt, {}});
    double total = 0.0;
    while (!eval_env_->done()) {
      const torch::Tensor input =
          torch::from_blob(obs.data(), {1, obs.size()}, torch::kFloat64).to(torch::kFloat32);
      const torch::Tensor action = agent_->act(input, /*deterministic=*/true).to(torch::kFloat64);
      total +=
          eval_env_->step(Eigen::Map<Eigen::VectorXd>(action.data_ptr<double>(), action.size(1)))
              .reward;
      obs = eval_env_->observation();
    }
    returns.push_back(total);
  }
  double mean = 0.0;
  for (double r : returns) mean += r;
  mean /= static_cast<double>(returns.size());
  if (stderr_out != nullptr) {
    double var = 0.0;
    for (double r : returns) var += (r - mean) * (r - mean);
    *stderr_out = returns.size() > 1 ? std::sqrt(var / static_cast<double>(returns.size() - 1) /
                                                 static_cast<double>(returns.size()))
                                     : 0.0;
  }
  return mean;
}

int64_t SacTrainer::run(int64_t stop_at, const std::function<void(const SacProgress&)>& progress) {
  stop_at = std::min(stop_at, config_.total_steps);
  const int obs_dim = env_->obsDim();
  const int action_dim = env_->actionDim();
  const hmd_sim::Bounds bounds = env_->actionBounds();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<float> obs_f(static_cast<size_t>(obs_dim)), next_f(obs_f.size());
  std::vector<float> action_f(static_cast<size_t>(action_dim));
  std::vector<float> state_f(static_cast<size_t>(env_->stateDim()));
  const auto started = std::chrono::steady_clock::now();
  const int64_t first_step = step_;
  auto last_report = started;
  // Progress reports the rate since the current phase began: the random-action steps before
  // learning starts run ~30x faster than the learning ones, so a rate since the start promises
  // an ETA of seconds for a stage of half an hour.
  auto phase_started = started;
  int64_t phase_first_step = step_;
  while (step_ < stop_at || episode_length_ > 0) {
    if (step_ == config_.random_steps && phase_first_step < step_) {
      phase_started = std::chrono::steady_clock::now();
      phase_first_step = step_;
    }
    Eigen::VectorXd action(action_dim);
    if (step_ < config_.random_steps) {
      for (int i = 0; i < action_dim; ++i) {
        action[i] = bounds.low[i] + (bounds.high[i] - bounds.low[i]) * uniform(action_rng_);
      }
    } else {
      const torch::Tensor input =
          torch::from_blob(observation_.data(), {1, obs_dim}, torch::kFloat64).to(torch::kFloat32);
      const torch::Tensor sampled = agent_->act(input, /*deterministic=*/false).contiguous();
      const float* values = sampled.data_ptr<float>();
      for (int i = 0; i < action_dim; ++i) action[i] = values[i];
    }
    const Eigen::VectorXd state = env_->state();
    const hmd_sim::StepResult result = env_->step(action);
    for (int i = 0; i < obs_dim; ++i) {
      obs_f[static_cast<size_t>(i)] = static_cast<float>(observation_[i]);
      next_f[static_cast<size_t>(i)] = static_cast<float>(result.observation[i]);
    }
    for (int i = 0; i < action_dim; ++i) {
      action_f[static_cast<size_t>(i)] = static_cast<float>(action[i]);
    }
    for (int i = 0; i < state.size(); ++i) {
      state_f[static_cast<size_t>(i)] = static_cast<float>(state[i]);
    }
    buffer_.add(obs_f.data(), action_f.data(), static_cast<float>(result.reward), next_f.data(),
                state_f.data(), result.terminated, result.truncated);
    observation_ = result.observation;
    episode_return_ += result.reward;
    ++episode_length_;
    ++step_;

    if (step_ > config_.random_steps) {
      const TransitionBatch batch = buffer_.sample(config_.batch, sample_rng_);
      const SacUpdateStats stats =
          agent_->update(rows(batch.observations, batch.size, obs_dim),
                         rows(batch.actions, batch.size, action_dim),
                         rows(batch.rewards, batch.size, 1).squeeze(1),
                         rows(batch.next_observations, batch.size, obs_dim),
                         rows(batch.terminals, batch.size, 1).squeeze(1));
      window_sum_.critic_loss += stats.critic_loss;
      window_sum_.actor_loss += stats.actor_loss;
      window_sum_.alpha += stats.alpha;
      window_sum_.entropy += stats.entropy;
      ++window_updates_;
    }
    if (step_ % kLossWindow == 0 && window_updates_ > 0) {
      const double n = window_updates_;
      const SacUpdateStats mean{window_sum_.critic_loss / n, window_sum_.actor_loss / n,
                                window_sum_.alpha / n, window_sum_.entropy / n};
      loss_history_.push_back(mean);
      std::ostringstream row;
      row.precision(9);
      row << step_ << "," << mean.critic_loss << "," << mean.actor_loss << "," << mean.alpha << ","
          << mean.entropy;
      appendCsv("train.csv", "step,critic_loss,actor_loss,alpha,entropy", row.str());
      window_sum_ = {};
      window_updates_ = 0;
    }
    if (step_ % config_.eval_every == 0) {
      double stderr_return = 0.0;
      last_eval_return_ = evaluate(config_.eval_episodes, &stderr_return);
      last_eval_score_ = env_->referenceScores().normalize(last_eval_return_);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::ostringstream row;
      row.precision(9);
      row << step_ << "," << config_.eval_episodes << "," << last_eval_return_ << ","
          << stderr_return << "," << last_eval_score_ << "," << episodes_ << ","
          << (seconds > 0 ? static_cast<double>(step_ - first_step) / seconds : 0.0);
      appendCsv("eval.csv",
                "step,eval_episodes,mean_return,stderr_return,normalized_score,train_episodes,"
                "steps_per_s",
                row.str());
      const std::string actor =
          (fs::path(out_dir_) / "actors" / ("actor-" + std::to_string(step_) + ".pt")).string();
      agent_->saveActor(actor);
      plotLearningCurve(out_dir_, env_->name(), config_.eval_episodes);
      fs::copy_file(actor, fs::path(out_dir_) / "actor.pt", fs::copy_options::overwrite_existing);
    }
    if (result.done()) {
      ++episodes_;
      if (step_ >= next_checkpoint_ || step_ >= stop_at) {
        while (next_checkpoint_ <= step_) next_checkpoint_ += config_.checkpoint_every;
        checkpoint();
      }
      startEpisode();
      if (step_ >= stop_at) break;
    }
    const auto now = std::chrono::steady_clock::now();
    if (progress && std::chrono::duration<double>(now - last_report).count() >= 1.0) {
      last_report = now;
      const double seconds = std::chrono::duration<double>(now - phase_started).count();
      progress({step_, stop_at,
                seconds > 0 ? static_cast<double>(step_ - phase_first_step) / seconds : 0.0,
                last_eval_return_, last_eval_score_, episodes_});
    }
  }
  return step_;
}

void SacTrainer::checkpoint() {
  const fs::path dir = fs::path(out_dir_) / "checkpoint";
  const fs::path partial = fs::path(out_dir_) / "checkpoint.partial";
  const fs::path old = fs::path(out_dir_) / "checkpoint.old";
  fs::remove_all(partial);
  fs::create_directories(partial);
  torch::serialize::OutputArchive archive;
  agent_->save(archive);
  archive.save_to((partial / "agent.pt").string());
  buffer_.save((partial / "buffer.bin").string());
  YAML::Emitter state;
  state << YAML::BeginMap << YAML::Key << "step" << YAML::Value << step_ << YAML::Key << "episodes"
        << YAML::Value << episodes_ << YAML::Key << "next_checkpoint" << YAML::Value
        << next_checkpoint_ << YAML::Key << "last_eval_return" << YAML::Value << last_eval_return_
        << YAML::Key << "last_eval_score" << YAML::Value << last_eval_score_ << YAML::Key
        << "window_updates" << YAML::Value << window_updates_ << YAML::Key << "window_sum"
        << YAML::Value << YAML::Flow << YAML::BeginSeq << window_sum_.critic_loss
        << window_sum_.actor_loss << window_sum_.alpha << window_sum_.entropy << YAML::EndSeq
        << YAML::Key << "sample_rng" << YAML::Value << rngText(sample_rng_) << YAML::Key
        << "action_rng" << YAML::Value << rngText(action_rng_) << YAML::EndMap;
  std::ofstream(partial / "state.yaml") << state.c_str() << "\n";
  // Swap in the complete checkpoint: at every instant one whole checkpoint exists (either name).
  fs::remove_all(old);
  if (fs::exists(dir)) fs::rename(dir, old);
  fs::rename(partial, dir);
  fs::remove_all(old);
}

bool SacTrainer::resume() {
  fs::path dir = fs::path(out_dir_) / "checkpoint";
  if (!fs::exists(dir / "state.yaml")) {
    // Killed between the two renames: the previous checkpoint is whole under its old name.
    const fs::path old = fs::path(out_dir_) / "checkpoint.old";
    if (!fs::exists(old / "state.yaml")) return false;
    dir = old;
  }
  const std::string file = (dir / "state.yaml").string();
  try {
    const YAML::Node state = YAML::LoadFile(file);
    step_ = state["step"].as<int64_t>();
    episodes_ = state["episodes"].as<int64_t>();
    next_checkpoint_ = state["next_checkpoint"].as<int64_t>();
    last_eval_return_ = state["last_eval_return"].as<double>();
    last_eval_score_ = state["last_eval_score"].as<double>();
    window_updates_ = state["window_updates"].as<int>();
    const auto sums = state["window_sum"].as<std::vector<double>>();
    window_sum_ = {sums.at(0), sums.at(1), sums.at(2), sums.at(3)};
    setRng(sample_rng_, state["sample_rng"].as<std::string>());
    setRng(action_rng_, state["action_rng"].as<std::string>());
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": unreadable SAC checkpoint state (" + e.what() + ")");
  }
  torch::serialize::InputArchive archive;
  archive.load_from((dir / "agent.pt").string());
  agent_->load(archive);
  buffer_.load((dir / "buffer.bin").string());
  // Rows written after the checkpoint belong to a run that did not reach the next one.
  truncateCsv("eval.csv", step_);
  truncateCsv("train.csv", step_);
  startEpisode();
  return true;
}

void SacTrainer::appendCsv(const std::string& file, const std::string& header,
                           const std::string& row) {
  const fs::path path = fs::path(out_dir_) / file;
  const bool fresh = !fs::exists(path);
  std::ofstream out(path, std::ios::app);
  if (fresh) out << header << "\n";
  out << row << "\n";
}

void SacTrainer::truncateCsv(const std::string& file, int64_t last_step) {
  const fs::path path = fs::path(out_dir_) / file;
  if (!fs::exists(path)) return;
  std::ifstream in(path);
  std::string line;
  std::string kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || std::stoll(line.substr(0, line.find(','))) <= last_step) kept += line + "\n";
    header = false;
  }
  in.close();
  const fs::path tmp = path.string() + ".tmp";
  std::ofstream(tmp) << kept;
  fs::rename(tmp, path);
}

}  // namespace hmd_planner
