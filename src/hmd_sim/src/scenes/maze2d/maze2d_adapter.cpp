#include "hmd_sim/scenes/maze2d/maze2d_adapter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>

#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/line_chart.h"
#include "hmd_sim/scenes/maze2d/cell_coverage.h"
#include "hmd_sim/scenes/maze2d/collector.h"
#include "hmd_sim/scenes/maze2d/maze2d_env.h"
#include "hmd_sim/scenes/maze2d/maze_plot.h"

namespace hmd_sim {

std::unique_ptr<MujocoEnv> Maze2dAdapter::makeEnv() const {
  return std::make_unique<Maze2dEnv>(spec_);
}

EpisodeSetup Maze2dAdapter::evaluationEpisode(const std::string& task, uint64_t seed) const {
  if (task != "single" && task != "multi") {
    throw std::invalid_argument("task: '" + task + "' is unknown, expected single or multi");
  }
  Maze2dEnv env(spec_);
  EpisodeSetup setup;
  setup.start = env.reset(ResetRequest{seed, std::nullopt, std::nullopt});
  setup.goal = cellCenter(spec_.layout.goalCell());
  if (task == "multi") {
    std::mt19937_64 rng(seed ^ 0x4D554C5449ULL);
    const auto& cells = spec_.layout.freeCells();
    std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
    const Cell here = cellAt(setup.start[0], setup.start[1]);
    Cell goal = cells[pick(rng)];
    while (goal == here) goal = cells[pick(rng)];
    setup.goal = cellCenter(goal);
  }
  return setup;
}

void Maze2dAdapter::requireValidStart(const Eigen::VectorXd& observation,
                                      const std::string& field) const {
  requireFreePosition(spec_.layout, observation.head<2>(), field);
}

void Maze2dAdapter::requireValidGoal(const Eigen::VectorXd& goal, const std::string& field) const {
  requireFreePosition(spec_.layout, goal.head<2>(), field);
}

double Maze2dAdapter::planFeasibility(const Eigen::MatrixXd& dense) const {
  if (dense.rows() < 2) return 1.0;
  const double clearance = Maze2dPhysics::kRadius - Maze2dPhysics::kMaxContactPenetration;
  // Walls are whole 1 m cells: probes a quarter cell apart cannot step over one.
  constexpr double kProbeSpacing = 0.25;
  int good = 0;
  for (Eigen::Index i = 0; i + 1 < dense.rows(); ++i) {
    const Eigen::Vector2d from = dense.row(i).head<2>().transpose();
    const Eigen::Vector2d to = dense.row(i + 1).head<2>().transpose();
    // Points at most kProbeSpacing apart: a short step's midpoint catches a segment that cuts a
    // wall corner, a long jump (a plan too short for its goal) is probed all along.
    const int pieces = std::max(2, static_cast<int>(std::ceil((to - from).norm() / kProbeSpacing)));
    bool ok = true;
    for (int k = 0; ok && k <= pieces; ++k) {
      const double f = static_cast<double>(k) / pieces;
      ok = spec_.layout.clearance((1 - f) * from + f * to) >= clearance;
    }
    good += ok ? 1 : 0;
  }
  return static_cast<double>(good) / static_cast<double>(dense.rows() - 1);
}

double Maze2dAdapter::planCost(const Eigen::MatrixXd& dense) const {
  double length = 0.0;
  for (Eigen::Index i = 0; i + 1 < dense.rows(); ++i) {
    length += (dense.row(i + 1).head<2>() - dense.row(i).head<2>()).norm();
  }
  return length;
}

bool Maze2dAdapter::stateFits(const Eigen::VectorXd& observation) const {
  return fitsAt(spec_.layout, observation.head<2>());
}

Bounds Maze2dAdapter::stateBox() const {
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(Maze2dEnv::kObsDim, -inf),
          Eigen::VectorXd::Constant(Maze2dEnv::kObsDim, inf)};
}

bool Maze2dAdapter::goalReached(const Eigen::VectorXd& observation,
                                const Eigen::VectorXd& goal) const {
  return (observation.head<2>() - goal.head<2>()).norm() <= Maze2dPhysics::kGoalRadius;
}

double Maze2dAdapter::controlPeriod() const { return Maze2dPhysics::kTimestep; }

double Maze2dAdapter::continuationGap() const {
  return 1.5 * std::sqrt(2.0) * Maze2dPhysics::kMaxSpeed * Maze2dPhysics::kTimestep;
}

bool Maze2dAdapter::labelRewardsFromStates(TrajectoryRecord& record) const {
  if (record.goal.size() < 2) {
    throw std::invalid_argument("trajectory " + std::to_string(record.id) + ": goal has " +
                                std::to_string(record.goal.size()) +
                                " values, expected 2 (x, y) for Maze2D's reward");
  }
  setSparseGoalRewards(record, Eigen::Vector2d(record.goal[0], record.goal[1]));
  return true;
}

std::unique_ptr<DatasetCoverage> Maze2dAdapter::makeDatasetCoverage() const {
  return std::make_unique<CellPairCoverage>(spec_.layout);
}

std::string Maze2dAdapter::describeDataset(const std::vector<TrajectoryRecord>& records) const {
  const CellPairCoverage coverage(spec_.layout);
  return formatDatasetStats(computeDatasetStats(records, &coverage));
}

namespace {

void drawCoverageShading(MazePlot& plot, const MazeLayout& layout,
                         const std::vector<TrajectoryRecord>& records) {
  const std::vector<bool> covered = coveredCellPairs(records, layout);
  const auto& cells = layout.freeCells();
  const size_t n = cells.size();
  for (size_t a = 0; a < n; ++a) {
    size_t reached = 0;
    for (size_t b = 0; b < n; ++b) reached += covered[a * n + b] ? 1 : 0;
    const double share = n > 1 ? static_cast<double>(reached) / static_cast<double>(n - 1) : 0.0;
    // White to dark green (BGR).
    plot.fillCell(cells[a], cv::Scalar(255 - 205 * share, 255 - 95 * share, 255 - 205 * share));
  }
}

}  // namespace

void Maze2dAdapter::plotDataset(const std::vector<TrajectoryRecord>& records,
                                const DatasetPicture& picture, const std::string& path) const {
  const CellPairCoverage coverage(spec_.layout);
  const DatasetStats stats = computeDatasetStats(records, &coverage);
  char title[240];
  if (picture.coverage_map) {
    MazePlot plot(spec_.layout, 40);
    drawCoverageShading(plot, spec_.layout, records);
    std::vector<const TrajectoryRecord*> longest;
    longest.reserve(records.size());
    for (const auto& r : records) longest.push_back(&r);
    const size_t shown = std::min<size_t>(3, longest.size());
    std::partial_sort(longest.begin(), longest.begin() + static_cast<std::ptrdiff_t>(shown),
                      longest.end(),
                      [](const auto* a, const auto* b) { return a->length() > b->length(); });
    for (size_t i = 0; i < shown; ++i) {
      plot.drawTrajectory(*longest[i], plotPalette(static_cast<int>(i)), 2);
    }
    std::snprintf(title, sizeof(title), "%s: %.1f%% covered, mean length %.0f",
                  picture.title.c_str(), 100.0 * stats.coverage, stats.mean_length);
    plot.drawTitle(title);
    plot.save(path);
    return;
  }
  std::vector<size_t> order(records.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(picture.seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(std::min(static_cast<size_t>(std::max(0, picture.sample)), order.size()));
  MazePlot plot(spec_.layout);
  for (size_t i = 0; i < order.size(); ++i) {
    plot.drawTrajectory(records[order[i]], plotPalette(static_cast<int>(i)));
  }
  std::snprintf(title, sizeof(title), "%s: %lld trajectories, mean length %.0f, coverage %.1f%%",
                picture.title.c_str(), static_cast<long long>(stats.trajectories),
                stats.mean_length, 100.0 * stats.coverage);
  plot.drawTitle(title);
  plot.save(path);
}

void Maze2dAdapter::plotEpisode(const EpisodePicture& picture, const std::string& path) const {
  MazePlot plot(spec_.layout, 56);
  auto points = [](const Eigen::MatrixXd& states) {
    std::vector<cv::Point2d> xy;
    for (Eigen::Index i = 0; i < states.rows(); ++i) xy.emplace_back(states(i, 0), states(i, 1));
    return xy;
  };
  plot.drawPath(points(picture.executed), cv::Scalar(160, 160, 160), 5);
  for (const auto& level : picture.plan) {
    const cv::Scalar colour = plotPalette(level.level + 2);
    const auto xy = points(level.states);
    plot.drawPath(xy, colour, level.level == 1 ? 2 : 1);
    if (level.level > 1 || picture.plan.size() == 1) {
      for (const auto& p : xy) plot.drawMarker(p, colour, 2 + 2 * level.level);
    }
  }
  if (picture.executed.rows() > 0) {
    plot.drawMarker({picture.executed(0, 0), picture.executed(0, 1)}, cv::Scalar(0, 0, 0), 7);
  }
  if (picture.goal.size() >= 2) {
    plot.drawMarker({picture.goal[0], picture.goal[1]}, cv::Scalar(0, 160, 0), 7);
  }
  plot.drawTitle(picture.title);
  plot.save(path);
}

std::vector<Eigen::Vector3d> Maze2dAdapter::planPoints(const Eigen::MatrixXd& states,
                                                       int /*stride*/,
                                                       const Eigen::Vector3d& /*origin*/) const {
  if (states.cols() < 2) {
    throw std::invalid_argument("plan states: " + std::to_string(states.cols()) +
                                " columns, expected >= 2 (x, y first)");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(states.rows()));
  for (Eigen::Index i = 0; i < states.rows(); ++i) {
    points.emplace_back(states(i, 0), states(i, 1), 0.05);
  }
  return points;
}

std::vector<Eigen::Vector3d> Maze2dAdapter::tracePath(const TrajectoryRecord& record) const {
  if (record.obs_dim < 2) {
    throw std::invalid_argument("trajectory " + std::to_string(record.id) + ": obs_dim " +
                                std::to_string(record.obs_dim) + ", expected >= 2 (x, y first)");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(record.length()));
  for (int t = 0; t < record.length(); ++t) {
    const float* s = record.observationAt(t);
    points.emplace_back(s[0], s[1], 0.05);
  }
  return points;
}

std::vector<TrajectoryRecord> Maze2dAdapter::collectDemonstrations(int64_t transitions,
                                                                   uint64_t seed,
                                                                   int threads) const {
  CollectConfig config;
  config.scene = spec_.name;
  config.kind = CollectKind::kStandard;
  config.transitions = transitions;
  config.seed = seed;
  config.threads = threads;
  return collect(config);
}

}  // namespace hmd_sim
