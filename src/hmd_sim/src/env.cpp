#include "hmd_sim/env.h"

#include <cmath>
#include <stdexcept>

namespace hmd_sim {

void requireFiniteVector(const Eigen::VectorXd& value, int size, const std::string& field) {
  if (value.size() != size) {
    throw std::invalid_argument(field + ": expected " + std::to_string(size) + " values, got " +
                                std::to_string(value.size()));
  }
  for (int i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i])) {
      throw std::invalid_argument(field + ": entry " + std::to_string(i) + " is not finite");
    }
  }
}

Eigen::VectorXd Env::reset(const ResetRequest& request) {
  resetScene(request);
  step_ = 0;
  time_limit_ = request.time_limit;
  last_reward_ = 0.0;
  truncated_ = false;
  terminated_ = isTerminal();
  return observation();
}

StepResult Env::step(const Eigen::VectorXd& action) {
  if (terminated_) {
    throw EpisodeEndedError("step: the episode terminated at step " + std::to_string(step_) + " (" +
                            terminalReason() + "); call reset");
  }
  if (truncated_) {
    throw EpisodeEndedError("step: the episode reached its time limit of " +
                            std::to_string(episodeSteps()) + " steps; call reset");
  }
  requireFiniteVector(action, actionDim(), "action");
  last_reward_ = advance(action);
  ++step_;
  terminated_ = isTerminal();
  truncated_ = !terminated_ && time_limit_ && step_ >= episodeSteps();
  return {observation(), last_reward_, terminated_, truncated_, info()};
}

void Env::setTaskSet(const std::string& task) {
  throw std::invalid_argument("task: scene '" + name() + "' has no task sets, so '" + task +
                              "' cannot be chosen; leave the task empty");
}

void Env::setState(const Eigen::VectorXd& state) {
  writeState(state);
  terminated_ = isTerminal();
  truncated_ = !terminated_ && time_limit_ && step_ >= episodeSteps();
}

}  // namespace hmd_sim
