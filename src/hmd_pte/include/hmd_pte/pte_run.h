#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hmd_pte/pte_config.h"
#include "hmd_pte/round_stats.h"
#include "hmd_pte/stitch_round.h"

namespace hmd_pte {

//! Everything a PTE run reads and where it writes.
struct PteRunSpec {
  std::string scene;       //!< e.g. maze2d-large; the base bag and the models must match it
  std::string base_bag;    //!< D0
  std::string models_dir;  //!< holds stitcher/ and inverse_dynamics/ (loadStitchModels)
  std::string out_dir;     //!< run.yaml, round-00.yaml, round-NN.bag and round-NN.yaml
  PteConfig config;
};

//! Hooks a CLI or node uses to report; all optional.
struct PteRunEvents {
  std::function<void(int round, bool resumed)> round_started;
  RoundProgressFn progress;
  std::function<void(const RoundStats&)> round_finished;
};

//! Runs rounds 1..R. A round is complete when its bag and its statistics file exist; complete
//! rounds are loaded, never rewritten, so a killed run resumes at the first incomplete round and
//! (same settings, same threads) produces the same bags as an uninterrupted one. The bag is
//! written atomically before its statistics. run.yaml records the settings; resuming with
//! different settings (other than a larger round count) throws naming the field. Returns the
//! statistics of rounds 0..R.
std::vector<RoundStats> runPte(const PteRunSpec& spec, const PteRunEvents& events = {});

std::string roundBagPath(const std::string& out_dir, int round);
std::string roundStatsPath(const std::string& out_dir, int round);
//! Statistics of every complete round of a run directory, round 0 first.
std::vector<RoundStats> loadRunStats(const std::string& out_dir);

}  // namespace hmd_pte
