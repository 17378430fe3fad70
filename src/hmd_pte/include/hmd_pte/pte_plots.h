#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hmd_pte/round_stats.h"
#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_pte {

//! Length distributions of rounds 0..R as one line per round (share of trajectories per bin).
void plotLengthHistograms(const std::vector<RoundStats>& rounds, const std::string& title,
                          const std::string& path);

//! The distribution of return per step (each trajectory's return over its length) of rounds
//! 0..R as one line per round (share of trajectories per bin, bins shared by all rounds): the
//! seed's picture of what stitching does to the data's quality on locomotion. `per_round[r]`
//! holds round r's values.
void plotReturnPerStepHistograms(const std::vector<std::vector<double>>& per_round,
                                 const std::string& title, const std::string& path);

//! A reference value from the paper at some round, drawn as a star.
struct PaperPoint {
  std::string label;
  int round = 0;
  double mean_length = 0.0;
  double coverage = 0.0;  //!< 0..1
};

//! Mean length and coverage against round, one line per run (e.g. Linear and Exponential).
void plotPteCurves(const std::vector<std::pair<std::string, std::vector<RoundStats>>>& runs,
                   const std::vector<PaperPoint>& paper, const std::string& title,
                   const std::string& path);

//! For a run directory: coverage-round-NN.png for rounds 0..R (round 0 from `base_bag`), each the
//! scene's dataset picture (SceneAdapter::plotDataset with coverage_map; Maze2D: free cells
//! shaded by the share of other free cells some trajectory reaches from them, white 0% .. dark
//! green 100%, and the longest trajectories), lengths.png and return-per-step.png. `label` names
//! the run in titles (e.g. "linear"). Returns the paths written.
std::vector<std::string> plotRun(const std::string& out_dir, const std::string& base_bag,
                                 const hmd_sim::SceneAdapter& scene, const std::string& label);

}  // namespace hmd_pte
