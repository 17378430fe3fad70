#include "hmd_sim/scenes/locomotion/locomotion_adapter.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "hmd_sim/line_chart.h"
#include "hmd_sim/return_stats.h"

namespace hmd_sim {

LocomotionAdapter::LocomotionAdapter(LocomotionSpec spec) : spec_(std::move(spec)) {
  const LocomotionEnv env(spec_);
  const mjModel* m = env.model();
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    // The observation leaves out qpos[0] (x): qpos index q is observation index q - 1.
    const int obs_index = m->jnt_qposadr[j] - 1;
    const mjtNum* range = m->jnt_range + 2 * static_cast<ptrdiff_t>(j);
    limits_.push_back({obs_index, {range[0], range[1]}});
  }
  velocity_begin_ = m->nq - 1;
  obs_dim_ = env.obsDim();
  control_period_ = env.dt();
}

std::unique_ptr<MujocoEnv> LocomotionAdapter::makeEnv() const {
  return std::make_unique<LocomotionEnv>(spec_);
}

EpisodeSetup LocomotionAdapter::evaluationEpisode(const std::string& task, uint64_t seed) const {
  if (task != "return") {
    throw std::invalid_argument("task: '" + task + "' is unknown for scene '" + spec_.name +
                                "', expected return");
  }
  LocomotionEnv env(spec_);
  return {env.reset(ResetRequest{seed, std::nullopt, std::nullopt}), Eigen::VectorXd()};
}

void LocomotionAdapter::requireValidStart(const Eigen::VectorXd& /*observation*/,
                                          const std::string& /*field*/) const {}

void LocomotionAdapter::requireValidGoal(const Eigen::VectorXd& /*goal*/,
                                         const std::string& field) const {
  throw std::invalid_argument(field + ": scene '" + spec_.name +
                              "' has no goal (it maximises return); leave " + field + " empty");
}

bool LocomotionAdapter::stateFits(const Eigen::VectorXd& observation) const {
  for (const auto& [index, range] : limits_) {
    const double angle = observation[index];
    if (angle < range.first - kJointTolerance || angle > range.second + kJointTolerance) {
      return false;
    }
  }
  for (Eigen::Index i = velocity_begin_; i < observation.size(); ++i) {
    if (std::abs(observation[i]) > spec_.velocity_clip + 1e-9) return false;
  }
  return true;
}

Bounds LocomotionAdapter::stateBox() const {
  const double inf = std::numeric_limits<double>::infinity();
  Bounds box{Eigen::VectorXd::Constant(obs_dim_, -inf), Eigen::VectorXd::Constant(obs_dim_, inf)};
  for (const auto& [index, range] : limits_) {
    box.low[index] = range.first;
    box.high[index] = range.second;
  }
  const Eigen::Index velocities = obs_dim_ - velocity_begin_;
  box.low.tail(velocities).setConstant(-spec_.velocity_clip);
  box.high.tail(velocities).setConstant(spec_.velocity_clip);
  return box;
}

double LocomotionAdapter::planFeasibility(const Eigen::MatrixXd& dense) const {
  if (dense.rows() == 0) return 1.0;
  int good = 0;
  for (Eigen::Index t = 0; t < dense.rows(); ++t) {
    good += stateFits(dense.row(t).transpose()) ? 1 : 0;
  }
  return static_cast<double>(good) / static_cast<double>(dense.rows());
}

std::vector<int> LocomotionAdapter::reachDims() const {
  std::vector<int> dims(static_cast<size_t>(obs_dim_));
  std::iota(dims.begin(), dims.end(), 0);
  return dims;
}

std::string LocomotionAdapter::describeDataset(const std::vector<TrajectoryRecord>& records) const {
  return formatReturnStats(computeReturnStats(records, spec_.reference));
}

void LocomotionAdapter::plotDataset(const std::vector<TrajectoryRecord>& records,
                                    const DatasetPicture& picture, const std::string& path) const {
  const ReturnStats stats = computeReturnStats(records, spec_.reference);
  char line[96];
  std::snprintf(line, sizeof(line), ", mean normalized return %.1f", stats.mean_normalized);
  const std::string title = picture.title + ": " + std::to_string(stats.trajectories) +
                            (stats.segments ? " segments" : " episodes" + std::string(line));
  plotReturnStats(stats, title, path);
}

void LocomotionAdapter::plotEpisode(const EpisodePicture& picture, const std::string& path) const {
  // Torso height (where a fall shows first) and forward velocity (what the reward pays for),
  // executed solid and planned dashed.
  const std::vector<std::pair<int, std::string>> dims = {{0, "torso height"},
                                                         {velocity_begin_, "x velocity"}};
  LineChart chart(picture.title, "step", "observation");
  for (size_t k = 0; k < dims.size(); ++k) {
    const auto& [d, name] = dims[k];
    const int colour = static_cast<int>(k);
    LineChart::Series executed{name, {}, plotPalette(colour), false};
    for (Eigen::Index t = 0; t < picture.executed.rows(); ++t) {
      executed.points.emplace_back(static_cast<double>(t), picture.executed(t, d));
    }
    chart.add(std::move(executed));
    if (picture.plan.empty()) continue;
    const Eigen::MatrixXd& dense = picture.plan.back().states;
    LineChart::Series planned{name + " (plan)", {}, plotPalette(colour), true};
    for (Eigen::Index t = 0; t < dense.rows(); ++t) {
      planned.points.emplace_back(static_cast<double>(t), dense(t, d));
    }
    chart.add(std::move(planned));
  }
  cv::Mat image(480, 900, CV_8UC3, cv::Scalar(255, 255, 255));
  chart.draw(image, {0, 0, 900, 480});
  savePng(image, path);
}

std::vector<Eigen::Vector3d> LocomotionAdapter::tracePath(const TrajectoryRecord& record) const {
  if (record.state_dim < 2 || record.states.empty()) {
    throw std::invalid_argument(
        "trajectory " + std::to_string(record.id) + ": no full states recorded (state_dim " +
        std::to_string(record.state_dim) + "), expected the qpos with x that make collect writes");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(record.length()));
  for (int t = 0; t < record.length(); ++t) {
    const float* s = record.stateAt(t);
    points.emplace_back(s[0], 0.0, s[1]);
  }
  return points;
}

std::vector<Eigen::Vector3d> LocomotionAdapter::planPoints(const Eigen::MatrixXd& states,
                                                           int stride,
                                                           const Eigen::Vector3d& origin) const {
  if (states.cols() != obs_dim_) {
    throw std::invalid_argument("plan states: " + std::to_string(states.cols()) +
                                " columns, expected scene '" + spec_.name + "''s " +
                                std::to_string(obs_dim_) + " observations");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(states.rows()));
  double x = origin.x();
  for (Eigen::Index i = 0; i < states.rows(); ++i) {
    if (i > 0) x += states(i - 1, velocity_begin_) * stride * control_period_;
    points.emplace_back(x, origin.y(), states(i, 0));
  }
  return points;
}

std::vector<TrajectoryRecord> LocomotionAdapter::collectDemonstrations(int64_t /*transitions*/,
                                                                       uint64_t /*seed*/,
                                                                       int /*threads*/) const {
  throw std::invalid_argument("scene '" + spec_.name +
                              "': locomotion data come from SAC policies, not a scripted "
                              "expert: make collect SCENE=" +
                              spec_.name + " KIND=random|medium|medium-replay|expert");
}

}  // namespace hmd_sim
