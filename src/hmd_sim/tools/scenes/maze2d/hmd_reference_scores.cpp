// Estimates a scene's D4RL-style reference returns (random policy = 0, expert = 100):
// `hmd_reference_scores --scene maze2d-giant [--episodes 100] [--seed 0]`.
#include <cstdio>
#include <iostream>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scenes/maze2d/reference_scores.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv, {"scene", "episodes", "seed", "threads"});
    const Maze2dSpec spec = loadMaze2dSpec(args.requiredText("scene"));
    const int episodes = static_cast<int>(args.integer("episodes", 100, 1, 1000000));
    ProgressLine line(std::cout, "episodes", episodes, "episodes");
    const ReferenceEstimate estimate = estimateReferenceScores(
        spec, episodes, args.unsignedInteger("seed", 0),
        static_cast<int>(args.integer("threads", 2, 1, 256)), [&](int done) { line.update(done); });
    line.finish(episodes);
    std::printf("scene: %s (episode_steps %d, %d episodes)\n", spec.name.c_str(),
                spec.episode_steps, episodes);
    std::printf("ref_min_score: %.2f  # random policy, stderr %.2f\n", estimate.random.mean,
                estimate.random.stderr_);
    std::printf("ref_max_score: %.2f  # waypoint expert, stderr %.2f\n", estimate.expert.mean,
                estimate.expert.stderr_);
    std::printf("shipped: ref_min_score %.2f, ref_max_score %.2f (%s)\n", spec.reference.min,
                spec.reference.max, spec.reference_source.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_reference_scores: " << e.what() << "\n";
    return 1;
  }
}
