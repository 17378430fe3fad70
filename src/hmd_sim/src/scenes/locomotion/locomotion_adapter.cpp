#include "hmd_sim/scenes/locomotion/locomotion_adapter.h"

#include <stdexcept>

namespace hmd_sim {

LocomotionAdapter::LocomotionAdapter(LocomotionSpec spec) : spec_(std::move(spec)) {
  const LocomotionEnv env(spec_);
  const mjModel* m = env.model();
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    // The observation leaves out qpos[0] (x): qpos index q is observation index q - 1.
    const int obs_index = m->jnt_qposadr[j] - 1;
    limits_.push_back({obs_index, {m->jnt_range[2 * j], m->jnt_range[2 * j + 1]}});
  }
  velocity_begin_ = m->nq - 1;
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

double LocomotionAdapter::planFeasibility(const Eigen::MatrixXd& dense) const {
  if (dense.rows() == 0) return 1.0;
  int good = 0;
  for (Eigen::Index t = 0; t < dense.rows(); ++t) {
    good += stateFits(dense.row(t).transpose()) ? 1 : 0;
  }
  return static_cast<double>(good) / static_cast<double>(dense.rows());
}

}  // namespace hmd_sim
