#include "hmd_pte/stitch_round.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

namespace hmd_pte {

uint64_t roundSeed(uint64_t run_seed, int round) {
  // splitmix64 of (seed, round): neighbouring seeds and rounds give unrelated streams.
  uint64_t z = run_seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(round) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

StitchRoundResult runStitchRound(Stitcher& stitcher,
                                 const std::vector<hmd_sim::TrajectoryRecord>& sources,
                                 const std::vector<hmd_sim::TrajectoryRecord>& targets,
                                 const TargetIndex& index, int round, const PteConfig& config,
                                 const RoundProgressFn& progress) {
  if (sources.empty()) {
    throw std::invalid_argument("round " + std::to_string(round) + ": S is empty");
  }
  if (targets.empty()) {
    throw std::invalid_argument("round " + std::to_string(round) + ": T is empty");
  }
  // A source that ended by termination (a fallen hopper) has no future to extend.
  std::vector<const hmd_sim::TrajectoryRecord*> open;
  open.reserve(sources.size());
  for (const auto& s : sources) {
    if (!s.terminated) open.push_back(&s);
  }
  if (open.empty()) {
    throw std::invalid_argument("round " + std::to_string(round) +
                                ": every trajectory of S ended by termination; none can be "
                                "extended");
  }
  const auto start = std::chrono::steady_clock::now();
  const uint64_t seed = roundSeed(config.seed, round);
  std::mt19937_64 rng(seed);
  at::Generator generator = hmd_planner::makeGenerator(seed);
  const bool by_transitions = config.transitions > 0;
  const int64_t budget = by_transitions ? config.transitions : config.stitches;
  // Attempts are bounded by stitches: a transition budget counts one stitch per source length.
  int64_t mean_source = 0;
  for (const auto* s : open) mean_source += s->length();
  mean_source = std::max<int64_t>(1, mean_source / static_cast<int64_t>(open.size()));
  const int64_t stitch_equivalent = by_transitions ? budget / mean_source + 1 : budget;
  const int64_t max_attempts = stitch_equivalent * config.max_attempts_per_stitch;

  StitchRoundResult result;
  int64_t transitions = 0;
  std::uniform_int_distribution<size_t> pick_source(0, open.size() - 1);
  auto met = [&] {
    return by_transitions ? transitions >= budget
                          : static_cast<int64_t>(result.trajectories.size()) >= budget;
  };
  while (!met()) {
    if (result.counts.attempted >= max_attempts) {
      std::ostringstream message;
      message << "round " << round << ": only " << result.counts.accepted << " stitches kept after "
              << result.counts.attempted
              << " attempts (no reachable target: " << result.counts.no_target
              << ", bridge in a wall: " << result.counts.wall
              << ", bridge step too long: " << result.counts.step
              << "); raise delta or max_attempts_per_stitch, or train the stitcher longer";
      throw std::runtime_error(message.str());
    }
    const int64_t remaining = by_transitions
                                  ? (budget - transitions) / mean_source + 1
                                  : budget - static_cast<int64_t>(result.trajectories.size());
    const int64_t batch = std::min<int64_t>(config.stitch.batch, std::max<int64_t>(remaining, 1));
    std::vector<const hmd_sim::TrajectoryRecord*> chosen;
    chosen.reserve(static_cast<size_t>(batch));
    for (int64_t b = 0; b < batch; ++b) chosen.push_back(open[pick_source(rng)]);
    auto stitched = stitcher.stitchBatch(chosen, targets, index, rng, generator, result.counts);
    for (auto& s : stitched) {
      if (met()) break;
      hmd_sim::TrajectoryRecord& t = s.trajectory;
      t.id = (static_cast<uint64_t>(round) << 40) | result.trajectories.size();
      t.round = static_cast<uint32_t>(round);
      t.seed = config.seed;
      transitions += t.length();
      result.counts.gap_sum += s.gap;
      result.trajectories.push_back(std::move(t));
    }
    if (progress) {
      RoundProgress p;
      p.round = round;
      p.accepted = static_cast<int64_t>(result.trajectories.size());
      p.attempted = result.counts.attempted;
      p.transitions = transitions;
      p.target = budget;
      p.budget_is_transitions = by_transitions;
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress(p);
    }
  }
  result.counts.accepted = static_cast<int64_t>(result.trajectories.size());
  // The whole round's wall time, so denoise_seconds / seconds is the denoising share.
  result.counts.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hmd_pte
