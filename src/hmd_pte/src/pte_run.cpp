#include "hmd_pte/pte_run.h"

#include <torch/torch.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_pte {
namespace {

namespace fs = std::filesystem;

std::string runFilePath(const std::string& out_dir) { return out_dir + "/run.yaml"; }

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal(); }

YAML::Node settingsNode(const PteRunSpec& spec, double max_step) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "scene" << YAML::Value << spec.scene;
  out << YAML::Key << "base_bag" << YAML::Value << absolute(spec.base_bag);
  out << YAML::Key << "models_dir" << YAML::Value << absolute(spec.models_dir);
  out << YAML::Key << "resolved_max_step" << YAML::Value << max_step;
  out << YAML::Key << "config" << YAML::Value;
  emitConfig(out, spec.config);
  out << YAML::EndMap;
  return YAML::Load(out.c_str());
}

// The first field whose value differs, "" when the settings agree.
std::string firstDifference(const YAML::Node& expected, const YAML::Node& found,
                            const std::string& prefix) {
  for (const auto& entry : expected) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node other = found[key];
    if (!other) return prefix + key;
    if (entry.second.IsMap()) {
      std::string inner = firstDifference(entry.second, other, prefix + key + ".");
      if (!inner.empty()) return inner;
    } else if (!other.IsScalar() || other.as<std::string>() != entry.second.as<std::string>()) {
      return prefix + key;
    }
  }
  return "";
}

void writeOrCheckRunFile(const PteRunSpec& spec, double max_step) {
  const std::string path = runFilePath(spec.out_dir);
  const YAML::Node settings = settingsNode(spec, max_step);
  if (fs::exists(path)) {
    YAML::Node existing;
    try {
      existing = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(path + ": cannot read the run settings (" + e.what() + ")");
    }
    const std::string field = firstDifference(settings, existing["settings"], "");
    if (!field.empty()) {
      throw std::invalid_argument(path + ": this directory holds a run with a different '" + field +
                                  "'; resume with the same settings or choose another OUT");
    }
  }
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "hmd_pte_run/1";
  out << YAML::Key << "rounds" << YAML::Value << spec.config.rounds;
  out << YAML::Key << "settings" << YAML::Value << settings << YAML::EndMap;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    file << out.c_str() << "\n";
    if (!file) throw std::runtime_error(path + ": cannot write the run settings");
  }
  fs::rename(tmp, path);
}

void requireMatchingBase(const std::vector<hmd_sim::TrajectoryRecord>& base, const PteRunSpec& spec,
                         const StitchModels& models) {
  if (base.empty()) throw std::invalid_argument(spec.base_bag + ": the base set D0 is empty");
  const auto& h = models.stitcher.header;
  for (const auto& r : base) {
    if (r.scene != spec.scene) {
      throw std::invalid_argument(spec.base_bag + ": trajectory " + std::to_string(r.id) +
                                  " is from scene '" + r.scene + "', expected '" + spec.scene +
                                  "'");
    }
    if (r.obs_dim != h.obs_dim || r.action_dim != h.action_dim) {
      throw std::invalid_argument(spec.base_bag + ": trajectory " + std::to_string(r.id) +
                                  " has dims (obs " + std::to_string(r.obs_dim) + ", action " +
                                  std::to_string(r.action_dim) + "), the models expect (obs " +
                                  std::to_string(h.obs_dim) + ", action " +
                                  std::to_string(h.action_dim) + ")");
    }
  }
}

bool roundComplete(const std::string& out_dir, int round) {
  return fs::exists(roundBagPath(out_dir, round)) && fs::exists(roundStatsPath(out_dir, round));
}

}  // namespace

std::string roundBagPath(const std::string& out_dir, int round) {
  char name[32];
  std::snprintf(name, sizeof(name), "/round-%02d.bag", round);
  return out_dir + name;
}

std::string roundStatsPath(const std::string& out_dir, int round) {
  char name[32];
  std::snprintf(name, sizeof(name), "/round-%02d.yaml", round);
  return out_dir + name;
}

std::vector<RoundStats> loadRunStats(const std::string& out_dir) {
  std::vector<RoundStats> stats;
  for (int r = 0; fs::exists(roundStatsPath(out_dir, r)); ++r) {
    stats.push_back(loadRoundStats(roundStatsPath(out_dir, r)));
  }
  if (stats.empty()) {
    throw std::runtime_error(out_dir + ": no round statistics (round-00.yaml) found");
  }
  return stats;
}

std::vector<RoundStats> runPte(const PteRunSpec& spec, const PteRunEvents& events) {
  const PteConfig& config = spec.config;
  config.validate();
  const std::shared_ptr<const hmd_sim::SceneAdapter> scene = hmd_sim::makeSceneAdapter(spec.scene);
  StitchModels models = loadStitchModels(spec.models_dir);
  const std::vector<hmd_sim::TrajectoryRecord> base = hmd_sim::readDatasetBag(spec.base_bag);
  requireMatchingBase(base, spec, models);
  const std::vector<double> reach_scale =
      config.stitch.normalize_reach ? spreadScale(base, scene->reachDims()) : std::vector<double>{};
  const double max_step = config.stitch.max_step > 0.0
                              ? config.stitch.max_step
                              : BridgeCheck::largestStep(base, scene->reachDims(), reach_scale) *
                                    config.stitch.step_margin;
  fs::create_directories(spec.out_dir);
  writeOrCheckRunFile(spec, max_step);
  torch::set_num_threads(config.threads);
  Stitcher stitcher(std::move(models), scene, config.stitch, max_step, reach_scale);

  // `coverage` measures each round alone; `rounds_union` accumulates rounds 1..r, recomputed from
  // the bags on a resume too, so a run's union never depends on which rounds were written by an
  // earlier invocation. Scenes without coverage report -1 (unknown).
  const std::unique_ptr<const hmd_sim::DatasetCoverage> coverage = scene->makeDatasetCoverage();
  const std::unique_ptr<hmd_sim::DatasetCoverage> rounds_union = scene->makeDatasetCoverage();
  auto add_to_union = [&](const std::vector<hmd_sim::TrajectoryRecord>& records) {
    return rounds_union ? rounds_union->add(records) : -1.0;
  };
  std::vector<RoundStats> all;
  const std::string base_stats = roundStatsPath(spec.out_dir, 0);
  const bool base_known = fs::exists(base_stats);
  all.push_back(base_known ? loadRoundStats(base_stats)
                           : RoundStats{0, hmd_sim::computeDatasetStats(base, coverage.get()), {}});
  all.back().union_coverage = coverage ? all.back().dataset.coverage : -1.0;
  if (!base_known) saveRoundStats(all.back(), base_stats);
  const TargetIndex base_index(base, config.stitch.max_prefix, config.stitch.delta,
                               scene->reachDims(), reach_scale);
  std::vector<hmd_sim::TrajectoryRecord> previous = base;
  for (int r = 1; r <= config.rounds; ++r) {
    const std::string bag = roundBagPath(spec.out_dir, r);
    if (roundComplete(spec.out_dir, r)) {
      if (events.round_started) events.round_started(r, true);
      previous = hmd_sim::readDatasetBag(bag);
      all.push_back(loadRoundStats(roundStatsPath(spec.out_dir, r)));
      all.back().union_coverage = add_to_union(previous);
      if (events.round_finished) events.round_finished(all.back());
      continue;
    }
    if (events.round_started) events.round_started(r, false);
    const bool linear = config.strategy == Strategy::kLinear;
    const std::vector<hmd_sim::TrajectoryRecord>& targets = linear ? base : previous;
    std::optional<TargetIndex> round_index;
    if (!linear) {
      round_index.emplace(previous, config.stitch.max_prefix, config.stitch.delta,
                          scene->reachDims(), reach_scale);
    }
    StitchRoundResult result =
        runStitchRound(stitcher, previous, targets, linear ? base_index : *round_index, r, config,
                       events.progress);
    hmd_sim::writeDatasetBag(bag, result.trajectories);
    all.push_back(
        {r, hmd_sim::computeDatasetStats(result.trajectories, coverage.get()), result.counts});
    all.back().union_coverage = add_to_union(result.trajectories);
    saveRoundStats(all.back(), roundStatsPath(spec.out_dir, r));
    if (events.round_finished) events.round_finished(all.back());
    previous = std::move(result.trajectories);
  }
  return all;
}

}  // namespace hmd_pte
