#include "hmd_planner/training/trainer.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hmd_planner/planning/model_files.h"

namespace hmd_planner {
namespace fs = std::filesystem;

namespace {

void copyModuleState(torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard no_grad;
  auto src = from.parameters();
  auto dst = to.parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  auto src_buffers = from.buffers();
  auto dst_buffers = to.buffers();
  for (size_t i = 0; i < src_buffers.size(); ++i) dst_buffers[i].copy_(src_buffers[i]);
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace

TrainerConfig parseTrainerConfig(const YAML::Node& node, const std::string& where) {
  TrainerConfig c;
  if (!node) return c;
  c.steps = optionalField<int64_t>(node, "steps", c.steps, where);
  c.batch = optionalField<int64_t>(node, "batch", c.batch, where);
  c.learning_rate = optionalField<double>(node, "learning_rate", c.learning_rate, where);
  c.ema_decay = optionalField<double>(node, "ema_decay", c.ema_decay, where);
  c.ema_start = optionalField<int64_t>(node, "ema_start", c.ema_start, where);
  c.ema_every = optionalField<int64_t>(node, "ema_every", c.ema_every, where);
  c.grad_clip = optionalField<double>(node, "grad_clip", c.grad_clip, where);
  c.log_every = optionalField<int64_t>(node, "log_every", c.log_every, where);
  c.checkpoint_every = optionalField<int64_t>(node, "checkpoint_every", c.checkpoint_every, where);
  c.seed = optionalField<uint64_t>(node, "seed", c.seed, where);
  c.threads = optionalField<int>(node, "threads", c.threads, where);
  const std::string precision =
      optionalField<std::string>(node, "precision", precisionName(c.precision), where);
  try {
    c.precision = parsePrecision(precision, where);
  } catch (const std::invalid_argument&) {
    throw ModelError(where + ": field 'precision' is '" + precision + "', expected fp32 or bf16");
  }
  auto require = [&](bool ok, const char* field, const char* expected) {
    if (!ok) throw ModelError(where + ": field '" + field + "' must be " + expected);
  };
  require(c.steps >= 1, "steps", ">= 1");
  require(c.batch >= 1, "batch", ">= 1");
  require(c.learning_rate > 0 && c.learning_rate < 1, "learning_rate", "in (0, 1)");
  require(c.ema_decay >= 0 && c.ema_decay < 1, "ema_decay", "in [0, 1)");
  require(c.ema_start >= 0, "ema_start", ">= 0");
  require(c.ema_every >= 1, "ema_every", ">= 1");
  require(c.grad_clip >= 0, "grad_clip", ">= 0");
  require(c.log_every >= 1, "log_every", ">= 1");
  require(c.checkpoint_every >= 1, "checkpoint_every", ">= 1");
  require(c.threads >= 1, "threads", ">= 1");
  return c;
}

void emitConfig(YAML::Emitter& out, const TrainerConfig& c) {
  out << YAML::BeginMap << YAML::Key << "steps" << YAML::Value << c.steps << YAML::Key << "batch"
      << YAML::Value << c.batch << YAML::Key << "learning_rate" << YAML::Value << c.learning_rate
      << YAML::Key << "ema_decay" << YAML::Value << c.ema_decay << YAML::Key << "ema_start"
      << YAML::Value << c.ema_start << YAML::Key << "ema_every" << YAML::Value << c.ema_every
      << YAML::Key << "grad_clip" << YAML::Value << c.grad_clip << YAML::Key << "log_every"
      << YAML::Value << c.log_every << YAML::Key << "checkpoint_every" << YAML::Value
      << c.checkpoint_every << YAML::Key << "seed" << YAML::Value << c.seed << YAML::Key
      << "threads" << YAML::Value << c.threads << YAML::Key << "precision" << YAML::Value
      << precisionName(c.precision) << YAML::EndMap;
}

Trainer::Trainer(TrainingObjective& objective, const Normalizer& normalizer, TrainerConfig config,
                 Provenance provenance, std::string model_dir, const DataParallelConfig& parallel)
    : objective_(objective),
      normalizer_(normalizer),
      config_(config),
      provenance_(std::move(provenance)),
      dir_(std::move(model_dir)),
      model_(objective.module()),
      ema_(objective.makeTwin()),
      averager_(parallel),
      generator_(makeGenerator(config.seed + static_cast<uint64_t>(parallel.rank))) {
  torch::set_num_threads(config_.threads);
  torch::manual_seed(config_.seed);
  objective_.setPrecision(config_.precision);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : model_->parameters()) averager_.averageTensor(p);
  }
  copyModuleState(*model_, *ema_);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      model_->parameters(), torch::optim::AdamOptions(config_.learning_rate));
}

void Trainer::updateEma() {
  torch::NoGradGuard no_grad;
  if (step_ < config_.ema_start) {
    copyModuleState(*model_, *ema_);
    return;
  }
  auto src = model_->parameters();
  auto dst = ema_->parameters();
  for (size_t i = 0; i < src.size(); ++i) {
    dst[i].mul_(config_.ema_decay).add_(src[i], 1.0 - config_.ema_decay);
  }
}

void Trainer::run(bool resume, const std::function<void(const TrainLogRow&)>& on_log) {
  if (averager_.config().rank == 0) fs::create_directories(dir_);
  if (resume) loadCheckpoint();
  model_->train();
  auto last = std::chrono::steady_clock::now();
  int64_t last_step = step_;
  double loss_sum = 0.0;
  int64_t loss_count = 0;
  while (step_ < config_.steps) {
    optimizer_->zero_grad();
    const torch::Tensor loss = objective_.loss(config_.batch, generator_);
    loss.backward();
    averager_.average(*model_);
    if (config_.grad_clip > 0) {
      torch::nn::utils::clip_grad_norm_(model_->parameters(), config_.grad_clip);
    }
    optimizer_->step();
    ++step_;
    if (step_ % config_.ema_every == 0) updateEma();
    loss_sum += loss.item<double>();
    ++loss_count;
    if (step_ % config_.log_every == 0 || step_ == config_.steps) {
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      seconds_ += dt;
      const TrainLogRow row{step_, loss_sum / static_cast<double>(loss_count),
                            dt > 0 ? static_cast<double>(step_ - last_step) / dt : 0.0, seconds_};
      log_.push_back(row);
      if (on_log) on_log(row);
      last = now;
      last_step = step_;
      loss_sum = 0.0;
      loss_count = 0;
    }
    const bool writer = averager_.config().rank == 0;
    if (writer && (step_ % config_.checkpoint_every == 0 || step_ == config_.steps)) {
      if (probe_) runProbe();
      saveCheckpoint();
      exportModel();
    }
  }
}

void Trainer::exportModel() const {
  fs::create_directories(dir_);
  saveWeights(*ema_, dir_ + "/weights.pt");
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "hmd_model/1";
  out << YAML::Key << "kind" << YAML::Value << objective_.kind();
  out << YAML::Key << "scene" << YAML::Value << provenance_.scene;
  out << YAML::Key << "obs_dim" << YAML::Value << provenance_.obs_dim;
  out << YAML::Key << "action_dim" << YAML::Value << provenance_.action_dim;
  out << YAML::Key << "weights" << YAML::Value << "weights.pt";
  out << YAML::Key << "normalizer" << YAML::Value;
  normalizer_.save(out);
  out << YAML::Key << "network" << YAML::Value;
  objective_.describe(out);
  out << YAML::Key << "trainer" << YAML::Value;
  emitConfig(out, config_);
  out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "datasets" << YAML::Value << provenance_.datasets;
  out << YAML::Key << "steps" << YAML::Value << step_;
  out << YAML::Key << "seed" << YAML::Value << config_.seed;
  out << YAML::Key << "git_commit" << YAML::Value << provenance_.git_commit;
  if (!provenance_.restarts.empty()) {
    out << YAML::Key << "restarted_from_weights_at" << YAML::Value << YAML::Flow
        << provenance_.restarts;
  }
  out << YAML::Key << "train_seconds" << YAML::Value << seconds_;
  out << YAML::Key << "written" << YAML::Value << utcNow();
  out << YAML::EndMap << YAML::EndMap;
  writeTextAtomically(dir_ + "/config.yaml", std::string(out.c_str()) + "\n");
  writeLog();
}

void Trainer::runProbe() {
  const auto start = std::chrono::steady_clock::now();
  const double share = probe_(ema_);
  validity_.push_back(
      {step_, share,
       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
}

void Trainer::writeLog() const {
  std::ostringstream csv;
  csv << "step,loss,steps_per_second,seconds\n";
  for (const auto& row : log_) {
    csv << row.step << "," << row.loss << "," << row.steps_per_second << "," << row.seconds << "\n";
  }
  writeTextAtomically(dir_ + "/train_log.csv", csv.str());
  if (validity_.empty()) return;
  std::ostringstream validity;
  validity << "step,valid_share,probe_seconds\n";
  for (const auto& row : validity_) {
    validity << row.step << "," << row.valid_share << "," << row.seconds << "\n";
  }
  writeTextAtomically(dir_ + "/plan_validity.csv", validity.str());
}

void Trainer::saveCheckpoint() const {
  // Build the new checkpoint beside the old one and swap directories, so a kill at any moment
  // leaves one complete checkpoint.
  const fs::path final_dir = fs::path(dir_) / "checkpoint";
  const fs::path tmp_dir = fs::path(dir_) / "checkpoint.tmp";
  const fs::path old_dir = fs::path(dir_) / "checkpoint.old";
  fs::remove_all(tmp_dir);
  fs::create_directories(tmp_dir);
  saveWeights(*model_, (tmp_dir / "model.pt").string());
  saveWeights(*ema_, (tmp_dir / "ema.pt").string());
  torch::save(*optimizer_, (tmp_dir / "optimizer.pt").string());
  torch::save(generator_.get_state(), (tmp_dir / "generator.pt").string());
  std::ostringstream log;
  log.precision(17);
  for (const auto& row : log_) {
    log << row.step << " " << row.loss << " " << row.steps_per_second << " " << row.seconds << "\n";
  }
  std::ostringstream validity;
  validity.precision(17);
  for (const auto& row : validity_) {
    validity << row.step << " " << row.valid_share << " " << row.seconds << "\n";
  }
  YAML::Emitter state;
  state << YAML::BeginMap << YAML::Key << "step" << YAML::Value << step_ << YAML::Key << "seconds"
        << YAML::Value << seconds_ << YAML::Key << "sampler" << YAML::Value << YAML::Literal
        << objective_.samplerState() << YAML::Key << "log" << YAML::Value << YAML::Literal
        << (log_.empty() ? std::string("\n") : log.str());
  if (!validity_.empty()) {
    state << YAML::Key << "validity" << YAML::Value << YAML::Literal << validity.str();
  }
  if (!provenance_.restarts.empty()) {
    state << YAML::Key << "restarts" << YAML::Value << YAML::Flow << provenance_.restarts;
  }
  state << YAML::EndMap;
  writeTextAtomically((tmp_dir / "state.yaml").string(), std::string(state.c_str()) + "\n");
  fs::remove_all(old_dir);
  if (fs::exists(final_dir)) fs::rename(final_dir, old_dir);
  fs::rename(tmp_dir, final_dir);
  fs::remove_all(old_dir);
}

void Trainer::loadCheckpoint() {
  const fs::path ckpt = fs::path(dir_) / "checkpoint";
  if (!fs::exists(ckpt / "state.yaml")) {
    throw ModelError(ckpt.string() + ": no checkpoint to resume from");
  }
  const std::string state_file = (ckpt / "state.yaml").string();
  const YAML::Node state = loadYamlFile(state_file);
  step_ = requireField<int64_t>(state, "step", state_file);
  seconds_ = requireField<double>(state, "seconds", state_file);
  objective_.setSamplerState(requireField<std::string>(state, "sampler", state_file));
  loadWeights(*model_, (ckpt / "model.pt").string());
  loadWeights(*ema_, (ckpt / "ema.pt").string());
  try {
    torch::load(*optimizer_, (ckpt / "optimizer.pt").string());
    torch::Tensor generator_state;
    torch::load(generator_state, (ckpt / "generator.pt").string());
    generator_.set_state(generator_state);
  } catch (const c10::Error& e) {
    throw ModelError(ckpt.string() + ": optimizer or generator state is unreadable");
  }
  log_.clear();
  std::istringstream log(requireField<std::string>(state, "log", state_file));
  TrainLogRow row;
  while (log >> row.step >> row.loss >> row.steps_per_second >> row.seconds) log_.push_back(row);
  // Checkpoints written before the probe existed have no validity log.
  validity_.clear();
  std::istringstream validity(optionalField<std::string>(state, "validity", "", state_file));
  ValidityRow point;
  while (validity >> point.step >> point.valid_share >> point.seconds) validity_.push_back(point);
  provenance_.restarts =
      optionalField<std::vector<int64_t>>(state, "restarts", provenance_.restarts, state_file);
}

void Trainer::startFromModel(const std::string& model_dir) {
  const std::string file = model_dir + "/config.yaml";
  const YAML::Node root = loadYamlFile(file);
  const std::string kind = requireField<std::string>(root, "kind", file);
  if (kind != objective_.kind()) {
    throw ModelError(file + ": field 'kind' is '" + kind + "', the recipe trains '" +
                     objective_.kind() + "'");
  }
  const YAML::Node provenance = root["provenance"];
  if (!provenance || !provenance.IsMap()) throw ModelError(file + ": missing map 'provenance'");
  const int64_t steps = requireField<int64_t>(provenance, "steps", file + ": provenance");
  if (steps < 1 || steps >= config_.steps) {
    throw ModelError(file + ": provenance.steps is " + std::to_string(steps) +
                     ", expected at least 1 and below the run's steps (" +
                     std::to_string(config_.steps) + ")");
  }
  // The stored weights are the EMA network; the raw network starts from them too, which a
  // restart (Adam's moments gone) cannot avoid, and the provenance records it.
  loadWeights(*ema_, model_dir + "/" + requireField<std::string>(root, "weights", file));
  copyModuleState(*ema_, *model_);
  step_ = steps;
  seconds_ = optionalField<double>(provenance, "train_seconds", 0.0, file + ": provenance");
  provenance_.restarts = optionalField<std::vector<int64_t>>(
      provenance, "restarted_from_weights_at", {}, file + ": provenance");
  provenance_.restarts.push_back(steps);
  // Seeded by the step: the batches after the restart are not the first ones replayed.
  generator_ = makeGenerator(config_.seed + static_cast<uint64_t>(averager_.config().rank) +
                             0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(steps));
  log_.clear();
  std::ifstream log_csv(model_dir + "/train_log.csv");
  std::string line;
  std::getline(log_csv, line);  // header
  while (std::getline(log_csv, line)) {
    TrainLogRow row;
    char comma = 0;
    std::istringstream fields(line);
    if (fields >> row.step >> comma >> row.loss >> comma >> row.steps_per_second >> comma >>
        row.seconds) {
      log_.push_back(row);
    }
  }
  validity_.clear();
  std::ifstream validity_csv(model_dir + "/plan_validity.csv");
  std::getline(validity_csv, line);
  while (std::getline(validity_csv, line)) {
    ValidityRow point;
    char comma = 0;
    std::istringstream fields(line);
    if (fields >> point.step >> comma >> point.valid_share >> comma >> point.seconds) {
      validity_.push_back(point);
    }
  }
}

}  // namespace hmd_planner
