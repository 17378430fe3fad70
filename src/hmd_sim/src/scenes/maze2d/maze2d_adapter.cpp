#include "hmd_sim/scenes/maze2d/maze2d_adapter.h"

#include <random>
#include <stdexcept>

#include "hmd_sim/maze2d_env.h"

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
  int good = 0;
  for (Eigen::Index i = 0; i + 1 < dense.rows(); ++i) {
    bool ok = true;
    // Three points per step catch a segment that cuts a wall corner.
    for (double f : {0.0, 0.5, 1.0}) {
      const Eigen::Vector2d p =
          (1 - f) * dense.row(i).head<2>().transpose() + f * dense.row(i + 1).head<2>().transpose();
      ok = ok && spec_.layout.clearance(p) >= clearance;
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

bool Maze2dAdapter::goalReached(const Eigen::VectorXd& observation,
                                const Eigen::VectorXd& goal) const {
  return (observation.head<2>() - goal.head<2>()).norm() <= Maze2dPhysics::kGoalRadius;
}

}  // namespace hmd_sim
