#include "hmd_sim/scenes/kitchen/kitchen_env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hmd_sim {

KitchenEnv::KitchenEnv(const std::string& scene) : KitchenEnv(loadKitchenSpec(scene)) {}

KitchenEnv::KitchenEnv(KitchenSpec spec)
    : MujocoEnv(loadModelFromFile(spec.model_file), spec.frame_skip),
      spec_(std::move(spec)),
      task_set_(spec_.task_sets.front()),
      goal_(spec_.goalCoordinates(task_set_.name)),
      noise_enabled_(spec_.observation_noise) {
  const mjModel* m = model();
  // The observation, the action mapping and the subtask indices read qpos as D4RL lays it out.
  if (m->nq != kCoordinates || m->nu != spec_.robot_dofs) {
    throw std::invalid_argument(spec_.model_file + ": expected 30 coordinates (9 robot, 21 " +
                                "objects) and 9 actuators, got nq " + std::to_string(m->nq) +
                                ", nu " + std::to_string(m->nu));
  }
  for (int i = 0; i < spec_.robot_dofs; ++i) {
    if (m->actuator_trntype[i] != mjTRN_JOINT ||
        m->jnt_qposadr[m->actuator_trnid[2 * static_cast<ptrdiff_t>(i)]] != i) {
      throw std::invalid_argument(spec_.model_file + ": actuator " + std::to_string(i) +
                                  " must drive robot joint " + std::to_string(i));
    }
  }
  reset(ResetRequest{});
}

Bounds KitchenEnv::observationBounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(obsDim(), -inf), Eigen::VectorXd::Constant(obsDim(), inf)};
}

Bounds KitchenEnv::actionBounds() const {
  return {Eigen::VectorXd::Constant(actionDim(), -1.0),
          Eigen::VectorXd::Constant(actionDim(), 1.0)};
}

Eigen::VectorXd KitchenEnv::state() const {
  const mjModel* m = model();
  Eigen::VectorXd s(stateDim());
  for (int i = 0; i < m->nq; ++i) s[i] = data()->qpos[i];
  for (int i = 0; i < m->nv; ++i) s[m->nq + i] = data()->qvel[i];
  return s;
}

EnvInfo KitchenEnv::info() const {
  Eigen::VectorXd coordinates(kCoordinates);
  for (int i = 0; i < kCoordinates; ++i) coordinates[i] = data()->qpos[i];
  EnvInfo info;
  for (const auto& subtask : spec_.subtasks) {
    info[subtask.name] = spec_.subtaskSatisfied(subtask.name, coordinates) ? 1.0 : 0.0;
  }
  // done_<name>: the task set's subtasks this episode has rewarded. A subtask once done stays
  // done even when a later move undoes it (D4RL removes it from the remaining list), so the
  // satisfied flags above cannot tell a client which ones the return counted.
  for (const auto& subtask : task_set_.subtasks) {
    info["done_" + subtask] = subtaskDone(subtask) ? 1.0 : 0.0;
  }
  info["completed"] = static_cast<double>(task_set_.subtasks.size() - remaining_.size());
  return info;
}

std::vector<std::string> KitchenEnv::statusLines() const {
  const size_t total = task_set_.subtasks.size();
  std::vector<std::string> lines{"task set " + task_set_.name + ": " +
                                 std::to_string(total - remaining_.size()) + " of " +
                                 std::to_string(total) + " done"};
  for (const auto& subtask : task_set_.subtasks) {
    lines.push_back(subtask + (subtaskDone(subtask) ? ": done" : ": to do"));
  }
  return lines;
}

bool KitchenEnv::subtaskDone(const std::string& subtask) const {
  return std::find(remaining_.begin(), remaining_.end(), subtask) == remaining_.end();
}

void KitchenEnv::setTaskSet(const std::string& task) {
  task_set_ = spec_.taskSet(task);
  goal_ = spec_.goalCoordinates(task);
  remaining_ = task_set_.subtasks;
  observe();
}

std::string KitchenEnv::terminalReason() const {
  return "every subtask of task set '" + task_set_.name + "' is done";
}

void KitchenEnv::resetScene(const ResetRequest& request) {
  if (request.goal && request.goal->size() > 0) {
    throw std::invalid_argument("goal: scene '" + spec_.name +
                                "' takes its goal from the task set (setTaskSet); leave goal "
                                "empty");
  }
  const mjModel* m = model();
  Eigen::VectorXd start = Eigen::VectorXd::Zero(stateDim());
  if (request.start) {
    requireFiniteVector(*request.start, stateDim(), "start (full state: qpos 30 ++ qvel 29)");
    start = *request.start;
  } else {
    start.head(kCoordinates) = spec_.init_qpos;
  }
  mj_resetData(m, mutableData());
  noise_rng_.seed(request.seed);
  remaining_ = task_set_.subtasks;
  writeState(start);
}

double KitchenEnv::advance(const Eigen::VectorXd& action) {
  const mjModel* m = model();
  mjData* d = mutableData();
  for (int i = 0; i < spec_.robot_dofs; ++i) {
    const double velocity = std::clamp(std::clamp(action[i], -1.0, 1.0) * spec_.action_scale,
                                       -spec_.velocity_limit, spec_.velocity_limit);
    const auto& [low, high] = spec_.position_bounds[i];
    const double target = std::clamp(observation_[i] + velocity * dt(), low, high);
    d->ctrl[i] = std::clamp(target, m->actuator_ctrlrange[2 * static_cast<ptrdiff_t>(i)],
                            m->actuator_ctrlrange[2 * static_cast<ptrdiff_t>(i) + 1]);
  }
  simulateCompensatingBias(spec_.robot_dofs);
  observe();
  // D4RL judges completion on the noisy object observation and removes a subtask once done.
  double reward = 0.0;
  std::vector<std::string> still_remaining;
  for (const auto& subtask : remaining_) {
    if (spec_.subtaskSatisfied(subtask, observation_)) {
      reward += 1.0;
    } else {
      still_remaining.push_back(subtask);
    }
  }
  remaining_ = std::move(still_remaining);
  return reward;
}

void KitchenEnv::writeState(const Eigen::VectorXd& state) {
  const mjModel* m = model();
  requireFiniteVector(state, stateDim(), "state (full state: qpos 30 ++ qvel 29)");
  mjData* d = mutableData();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = state[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = state[m->nq + i];
  mj_normalizeQuat(m, d->qpos);
  // The servos hold the pose they start in.
  for (int i = 0; i < spec_.robot_dofs; ++i) d->ctrl[i] = d->qpos[i];
  mj_forward(m, d);
  observe();
}

void KitchenEnv::observe() {
  const mjData* d = data();
  observation_.resize(obsDim());
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < kCoordinates; ++i) {
    const double amplitude =
        i < spec_.robot_dofs ? spec_.robot_noise[i] : spec_.object_noise[i - spec_.robot_dofs];
    observation_[i] = d->qpos[i] + (noise_enabled_ ? amplitude * unit(noise_rng_) : 0.0);
  }
  observation_.tail(kCoordinates) = goal_;
}

}  // namespace hmd_sim
