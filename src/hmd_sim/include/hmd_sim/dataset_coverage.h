#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! How much of a scene a set of trajectories connects, in the scene's own terms (Maze2D: ordered
//! pairs of free cells that some trajectory visits in that order), and the union over several
//! sets (the PTE rounds a planner trains on). A scene family provides it through
//! SceneAdapter::makeDatasetCoverage; scenes without a notion of coverage provide none.
class DatasetCoverage {
 public:
  struct Count {
    int64_t covered = 0;
    int64_t total = 0;
    double share() const {
      return total > 0 ? static_cast<double>(covered) / static_cast<double>(total) : 0.0;
    }
  };

  virtual ~DatasetCoverage() = default;
  //! What `records` alone cover.
  virtual Count of(const std::vector<TrajectoryRecord>& records) const = 0;
  //! Adds what `records` cover to the union; returns the union's share so far.
  virtual double add(const std::vector<TrajectoryRecord>& records) = 0;
  //! What is counted, for reports (e.g. "ordered cell pairs").
  virtual std::string unit() const = 0;
};

}  // namespace hmd_sim
