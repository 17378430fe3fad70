#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "hmd_sim/scene_spec.h"

namespace hmd_sim {

//! Box bounds of a vector quantity.
struct Bounds {
  Eigen::VectorXd low;
  Eigen::VectorXd high;
};

//! How an episode starts. Unset start or goal: the scene's random start and default goal.
struct ResetRequest {
  uint64_t seed = 0;
  std::optional<Eigen::VectorXd> start;
  std::optional<Eigen::VectorXd> goal;
};

struct StepResult {
  Eigen::VectorXd observation;
  double reward = 0.0;
  bool done = false;  //!< the episode reached episodeSteps()
};

//! The interface every scene implements (Maze2D now; Hopper, Walker2d and Kitchen next).
//! Bad arguments throw std::invalid_argument naming the field and what was expected, and leave
//! the environment unchanged.
class Env {
 public:
  virtual ~Env() = default;

  virtual const std::string& name() const = 0;
  virtual int obsDim() const = 0;
  virtual int actionDim() const = 0;
  virtual int stateDim() const = 0;  //!< size of state() / setState()
  virtual double dt() const = 0;
  virtual int episodeSteps() const = 0;
  virtual Bounds observationBounds() const = 0;
  virtual Bounds actionBounds() const = 0;
  virtual ReferenceScores referenceScores() const = 0;

  virtual Eigen::VectorXd reset(const ResetRequest& request) = 0;
  virtual StepResult step(const Eigen::VectorXd& action) = 0;

  virtual Eigen::VectorXd observation() const = 0;
  virtual double reward() const = 0;  //!< reward of the current state
  virtual bool done() const = 0;
  virtual int stepIndex() const = 0;
  virtual Eigen::VectorXd goal() const = 0;

  virtual Eigen::VectorXd state() const = 0;
  virtual void setState(const Eigen::VectorXd& state) = 0;
};

//! Throws std::invalid_argument unless `value` has `size` finite entries.
void requireFiniteVector(const Eigen::VectorXd& value, int size, const std::string& field);

}  // namespace hmd_sim
