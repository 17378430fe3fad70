#include "hmd_pte/round_stats.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hmd_planner/planning/model_files.h"

namespace hmd_pte {

using hmd_planner::requireField;

void saveRoundStats(const RoundStats& stats, const std::string& path) {
  const auto& d = stats.dataset;
  const auto& c = stats.counts;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "round" << YAML::Value << stats.round;
  out << YAML::Key << "trajectories" << YAML::Value << d.trajectories;
  out << YAML::Key << "transitions" << YAML::Value << d.transitions;
  out << YAML::Key << "min_length" << YAML::Value << d.min_length;
  out << YAML::Key << "mean_length" << YAML::Value << d.mean_length;
  out << YAML::Key << "max_length" << YAML::Value << d.max_length;
  out << YAML::Key << "mean_return_per_step" << YAML::Value << d.mean_return_per_step;
  out << YAML::Key << "coverage" << YAML::Value << d.coverage;
  out << YAML::Key << "covered_pairs" << YAML::Value << d.covered_pairs;
  out << YAML::Key << "total_pairs" << YAML::Value << d.total_pairs;
  out << YAML::Key << "union_coverage" << YAML::Value << stats.union_coverage;
  out << YAML::Key << "histogram" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "bin_width" << YAML::Value << d.histogram.bin_width;
  out << YAML::Key << "first_bin" << YAML::Value << d.histogram.first_bin;
  out << YAML::Key << "counts" << YAML::Value << YAML::Flow << d.histogram.counts;
  out << YAML::EndMap;
  out << YAML::Key << "stitches" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "attempted" << YAML::Value << c.attempted;
  out << YAML::Key << "accepted" << YAML::Value << c.accepted;
  out << YAML::Key << "no_target" << YAML::Value << c.no_target;
  out << YAML::Key << "wall" << YAML::Value << c.wall;
  out << YAML::Key << "step" << YAML::Value << c.step;
  out << YAML::Key << "gap_sum" << YAML::Value << c.gap_sum;
  out << YAML::Key << "mean_gap" << YAML::Value << stats.mean_gap();
  out << YAML::Key << "denoise_seconds" << YAML::Value << c.denoise_seconds;
  out << YAML::Key << "seconds" << YAML::Value << c.seconds;
  out << YAML::EndMap;
  out << YAML::EndMap;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    file << out.c_str() << "\n";
    if (!file) throw std::runtime_error(path + ": cannot write round statistics");
  }
  std::filesystem::rename(tmp, path);
}

RoundStats loadRoundStats(const std::string& path) {
  const YAML::Node node = hmd_planner::loadYamlFile(path);
  RoundStats stats;
  auto& d = stats.dataset;
  stats.round = requireField<int>(node, "round", path);
  d.trajectories = requireField<int64_t>(node, "trajectories", path);
  d.transitions = requireField<int64_t>(node, "transitions", path);
  d.min_length = requireField<int>(node, "min_length", path);
  d.mean_length = requireField<double>(node, "mean_length", path);
  d.max_length = requireField<int>(node, "max_length", path);
  // Absent from statistics written before it was recorded.
  d.mean_return_per_step = hmd_planner::optionalField(node, "mean_return_per_step", 0.0, path);
  d.coverage = requireField<double>(node, "coverage", path);
  d.covered_pairs = requireField<int64_t>(node, "covered_pairs", path);
  d.total_pairs = requireField<int64_t>(node, "total_pairs", path);
  if (node["union_coverage"]) {
    stats.union_coverage = requireField<double>(node, "union_coverage", path);
  }
  const YAML::Node hist = node["histogram"];
  if (!hist) throw hmd_planner::ModelError(path + ": missing field 'histogram'");
  d.histogram.bin_width = requireField<int>(hist, "bin_width", path);
  d.histogram.first_bin = requireField<int>(hist, "first_bin", path);
  d.histogram.counts = requireField<std::vector<int64_t>>(hist, "counts", path);
  const YAML::Node s = node["stitches"];
  if (!s) throw hmd_planner::ModelError(path + ": missing field 'stitches'");
  auto& c = stats.counts;
  c.attempted = requireField<int64_t>(s, "attempted", path);
  c.accepted = requireField<int64_t>(s, "accepted", path);
  c.no_target = requireField<int64_t>(s, "no_target", path);
  c.wall = requireField<int64_t>(s, "wall", path);
  c.step = requireField<int64_t>(s, "step", path);
  c.gap_sum = requireField<double>(s, "gap_sum", path);
  c.denoise_seconds = requireField<double>(s, "denoise_seconds", path);
  c.seconds = requireField<double>(s, "seconds", path);
  return stats;
}

std::string formatRoundStats(const RoundStats& stats) {
  const auto& d = stats.dataset;
  const auto& c = stats.counts;
  char line[512];
  if (stats.round == 0) {
    std::snprintf(line, sizeof(line),
                  "round 0 (base): %lld trajectories, %lld transitions, mean length %.1f, max %d, "
                  "return per step %.3f, coverage %.2f%%",
                  static_cast<long long>(d.trajectories), static_cast<long long>(d.transitions),
                  d.mean_length, d.max_length, d.mean_return_per_step, 100.0 * d.coverage);
  } else {
    const double rate = c.seconds > 0.0 ? static_cast<double>(c.accepted) / c.seconds : 0.0;
    char union_part[48] = "";
    if (stats.union_coverage >= 0.0) {
      std::snprintf(union_part, sizeof(union_part), " (rounds 1..%d: %.2f%%)", stats.round,
                    100.0 * stats.union_coverage);
    }
    std::snprintf(line, sizeof(line),
                  "round %d: %lld trajectories, %lld transitions, mean length %.1f, max %d, "
                  "return per step %.3f, coverage %.2f%%%s, mean gap %.3f, kept %lld of %lld (no "
                  "target %lld, wall %lld, step %lld), %.1f stitches/s, denoising %.0f%% of %.1f s",
                  stats.round, static_cast<long long>(d.trajectories),
                  static_cast<long long>(d.transitions), d.mean_length, d.max_length,
                  d.mean_return_per_step, 100.0 * d.coverage, union_part, stats.mean_gap(),
                  static_cast<long long>(c.accepted), static_cast<long long>(c.attempted),
                  static_cast<long long>(c.no_target), static_cast<long long>(c.wall),
                  static_cast<long long>(c.step), rate,
                  c.seconds > 0.0 ? 100.0 * c.denoise_seconds / c.seconds : 0.0, c.seconds);
  }
  return line;
}

}  // namespace hmd_pte
