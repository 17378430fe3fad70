#include "hmd_sim/scenes/kitchen/kitchen_adapter.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>

#include "hmd_sim/line_chart.h"
#include "hmd_sim/return_stats.h"
#include "hmd_sim/scenes/kitchen/kitchen_dataset.h"
#include "hmd_sim/scenes/kitchen/kitchen_env.h"

namespace hmd_sim {
KitchenAdapter::KitchenAdapter(KitchenSpec spec) : spec_(std::move(spec)) {
  const KitchenEnv env(spec_);
  const mjModel* m = env.model();
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (!m->jnt_limited[j] || (type != mjJNT_HINGE && type != mjJNT_SLIDE)) continue;
    limits_.push_back({m->jnt_qposadr[j],
                       {m->jnt_range[2 * static_cast<ptrdiff_t>(j)],
                        m->jnt_range[2 * static_cast<ptrdiff_t>(j) + 1]}});
  }
  control_period_ = env.dt();
  nq_ = m->nq;
  obs_dim_ = env.obsDim();
  state_dim_ = env.stateDim();
}

KitchenAdapter::~KitchenAdapter() = default;

std::unique_ptr<MujocoEnv> KitchenAdapter::makeEnv() const {
  return std::make_unique<KitchenEnv>(spec_);
}

EpisodeSetup KitchenAdapter::evaluationEpisode(const std::string& task, uint64_t seed) const {
  KitchenEnv env(spec_);
  env.setTaskSet(task);
  return {env.reset(ResetRequest{seed, std::nullopt, std::nullopt}), Eigen::VectorXd()};
}

void KitchenAdapter::requireValidStart(const Eigen::VectorXd& /*observation*/,
                                       const std::string& /*field*/) const {}

void KitchenAdapter::requireValidGoal(const Eigen::VectorXd& /*goal*/,
                                      const std::string& field) const {
  throw std::invalid_argument(field + ": scene '" + spec_.name +
                              "' takes its goal from the task set (partial, mixed, complete); "
                              "leave " +
                              field + " empty");
}

bool KitchenAdapter::stateFits(const Eigen::VectorXd& observation) const {
  for (const auto& [index, range] : limits_) {
    const double value = observation[index];
    if (!(value >= range.first - kJointTolerance && value <= range.second + kJointTolerance)) {
      return false;
    }
  }
  return true;
}

Bounds KitchenAdapter::stateBox() const {
  const double inf = std::numeric_limits<double>::infinity();
  Bounds box{Eigen::VectorXd::Constant(obs_dim_, -inf), Eigen::VectorXd::Constant(obs_dim_, inf)};
  for (const auto& [index, range] : limits_) {
    box.low[index] = range.first;
    box.high[index] = range.second;
  }
  return box;
}

double KitchenAdapter::planFeasibility(const Eigen::MatrixXd& dense) const {
  if (dense.rows() == 0) return 1.0;
  int good = 0;
  for (Eigen::Index t = 0; t < dense.rows(); ++t) good += stateFits(dense.row(t).transpose());
  return static_cast<double>(good) / static_cast<double>(dense.rows());
}

std::vector<int> KitchenAdapter::reachDims() const {
  std::vector<int> dims(KitchenEnv::kCoordinates);
  std::iota(dims.begin(), dims.end(), 0);
  return dims;
}

bool KitchenAdapter::labelRewardsFromStates(TrajectoryRecord& record) const {
  return labelKitchenRewards(record, spec_);
}

std::string KitchenAdapter::describeDataset(const std::vector<TrajectoryRecord>& records) const {
  std::ostringstream text;
  text << formatReturnStats(computeReturnStats(records, spec_.reference));
  text << "subtasks done at the last step (share of trajectories):";
  for (const auto& subtask : spec_.subtasks) {
    int done = 0;
    for (const auto& record : records) {
      if (record.length() == 0 || record.obs_dim < KitchenEnv::kCoordinates) continue;
      const float* last = record.observationAt(record.length() - 1);
      Eigen::VectorXd observation(KitchenEnv::kCoordinates);
      for (int i = 0; i < KitchenEnv::kCoordinates; ++i) observation[i] = last[i];
      done += spec_.subtaskSatisfied(subtask.name, observation);
    }
    char share[64];
    std::snprintf(share, sizeof(share), " %s %.0f%%", subtask.name.c_str(),
                  records.empty() ? 0.0 : 100.0 * done / static_cast<double>(records.size()));
    text << share;
  }
  text << "\n";
  return text.str();
}

void KitchenAdapter::plotDataset(const std::vector<TrajectoryRecord>& records,
                                 const DatasetPicture& picture, const std::string& path) const {
  const ReturnStats stats = computeReturnStats(records, spec_.reference);
  plotReturnStats(stats,
                  picture.title + ": " + std::to_string(stats.trajectories) +
                      (stats.segments ? " segments" : " demonstrations"),
                  path);
}

void KitchenAdapter::plotEpisode(const EpisodePicture& picture, const std::string& path) const {
  LineChart chart(picture.title, "step", "distance to the subtask's goal");
  for (size_t k = 0; k < spec_.subtasks.size(); ++k) {
    const KitchenSubtask& subtask = spec_.subtasks[k];
    const int colour = static_cast<int>(k);
    LineChart::Series executed{subtask.name, {}, plotPalette(colour), false};
    for (Eigen::Index t = 0; t < picture.executed.rows(); ++t) {
      executed.points.emplace_back(static_cast<double>(t),
                                   subtask.distance(picture.executed.row(t).transpose()));
    }
    chart.add(std::move(executed));
    if (picture.plan.empty()) continue;
    const Eigen::MatrixXd& dense = picture.plan.back().states;
    LineChart::Series planned{subtask.name + " (plan)", {}, plotPalette(colour), true};
    for (Eigen::Index t = 0; t < dense.rows(); ++t) {
      planned.points.emplace_back(static_cast<double>(t),
                                  subtask.distance(dense.row(t).transpose()));
    }
    chart.add(std::move(planned));
  }
  cv::Mat image(520, 960, CV_8UC3, cv::Scalar(255, 255, 255));
  chart.draw(image, {0, 0, 960, 520});
  savePng(image, path);
}

std::vector<Eigen::Vector3d> KitchenAdapter::handPositions(
    Eigen::Index rows, const std::function<void(Eigen::Index, Eigen::VectorXd&)>& fill) const {
  const std::lock_guard<std::mutex> lock(hand_mutex_);
  if (!hand_env_) hand_env_ = std::make_unique<KitchenEnv>(spec_);
  const int site = mj_name2id(hand_env_->model(), mjOBJ_SITE, "end_effector");
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(rows));
  Eigen::VectorXd state = Eigen::VectorXd::Zero(state_dim_);
  for (Eigen::Index t = 0; t < rows; ++t) {
    fill(t, state);
    hand_env_->setState(state);
    const mjtNum* p = hand_env_->data()->site_xpos + 3 * static_cast<ptrdiff_t>(site);
    points.emplace_back(p[0], p[1], p[2]);
  }
  return points;
}

std::vector<Eigen::Vector3d> KitchenAdapter::tracePath(const TrajectoryRecord& record) const {
  if (record.state_dim != state_dim_ || record.states.empty()) {
    throw std::invalid_argument("trajectory " + std::to_string(record.id) +
                                ": no full states recorded (state_dim " +
                                std::to_string(record.state_dim) + "), expected " +
                                std::to_string(state_dim_) + " as make collect writes");
  }
  return handPositions(record.length(), [&](Eigen::Index t, Eigen::VectorXd& state) {
    const float* s = record.stateAt(static_cast<int>(t));
    for (int i = 0; i < state_dim_; ++i) state[i] = s[i];
  });
}

std::vector<Eigen::Vector3d> KitchenAdapter::planPoints(const Eigen::MatrixXd& states,
                                                        int /*stride*/,
                                                        const Eigen::Vector3d& /*origin*/) const {
  if (states.cols() != obs_dim_) {
    throw std::invalid_argument("plan states: " + std::to_string(states.cols()) +
                                " columns, expected the kitchen's " + std::to_string(obs_dim_) +
                                " observations");
  }
  // At rest: only the positions decide where the hand is.
  return handPositions(states.rows(), [&](Eigen::Index t, Eigen::VectorXd& state) {
    state.head(nq_) = states.row(t).head(nq_).transpose();
  });
}

std::vector<TrajectoryRecord> KitchenAdapter::collectDemonstrations(int64_t transitions,
                                                                    uint64_t seed,
                                                                    int threads) const {
  KitchenPoolConfig config;
  config.transitions = transitions;
  config.seed = seed;
  config.threads = threads;
  return kitchenDataset(collectKitchenPool(config), "partial", spec_);
}

}  // namespace hmd_sim
