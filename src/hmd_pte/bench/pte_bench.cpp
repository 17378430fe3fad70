// One Linear PTE round on a base set, timed: stitches/s, transitions/s, the share of the round
// spent in the stitcher's denoising, and the bag write. `hmd_pte_bench --scene maze2d-large
// --base d0.bag --models DIR --transitions 1000000`.
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "hmd_pte/stitch_round.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scene_registry.h"

int main(int argc, char** argv) {
  using namespace hmd_pte;
  try {
    const hmd_sim::CliArgs args(argc, argv,
                                {"scene", "base", "models", "transitions", "stitches", "batch",
                                 "steps", "threads", "seed", "smooth", "delta", "source-context"});
    const auto scene = hmd_sim::makeSceneAdapter(args.requiredText("scene"));
    PteConfig config;
    config.transitions = args.integer("transitions", 0, 0, 1'000'000'000);
    config.stitches = args.integer("stitches", config.transitions > 0 ? 0 : 2000, 0, 100'000'000);
    config.stitch.batch = static_cast<int>(args.integer("batch", config.stitch.batch, 1, 4096));
    config.stitch.steps = static_cast<int>(args.integer("steps", config.stitch.steps, 1, 1000));
    config.threads = static_cast<int>(args.integer("threads", 2, 1, 64));
    config.stitch.smooth_iterations =
        static_cast<int>(args.integer("smooth", config.stitch.smooth_iterations, 0, 10000));
    config.stitch.source_context =
        static_cast<int>(args.integer("source-context", config.stitch.source_context, 1, 10000));
    config.stitch.delta = args.real("delta", config.stitch.delta, 1e-6, 100.0);
    config.seed = args.unsignedInteger("seed", 0);
    config.validate();
    torch::set_num_threads(config.threads);

    const auto base = hmd_sim::readDatasetBag(args.requiredText("base"));
    if (base.empty()) throw std::invalid_argument("--base: the base bag holds no trajectories");
    const double max_step =
        BridgeCheck::largestStep(base, scene->reachDims()) * config.stitch.step_margin;
    Stitcher stitcher(loadStitchModels(args.requiredText("models")), scene, config.stitch,
                      max_step);
    const auto index_start = std::chrono::steady_clock::now();
    const TargetIndex index(base, config.stitch.max_prefix, config.stitch.delta,
                            scene->reachDims());
    const double index_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - index_start).count();

    hmd_sim::ProgressLine line(std::cout, "round 1",
                               config.transitions > 0 ? config.transitions : config.stitches,
                               config.transitions > 0 ? "transitions" : "stitches");
    const StitchRoundResult result =
        runStitchRound(stitcher, base, base, index, 1, config, [&](const RoundProgress& p) {
          line.update(p.budget_is_transitions ? p.transitions : p.accepted);
        });
    int64_t transitions = 0;
    for (const auto& t : result.trajectories) transitions += t.length();
    line.finish(config.transitions > 0 ? transitions : result.counts.accepted);

    const std::string bag = (std::filesystem::temp_directory_path() /
                             ("hmd_pte_bench_" + std::to_string(::getpid()) + ".bag"))
                                .string();
    const auto write_start = std::chrono::steady_clock::now();
    hmd_sim::writeDatasetBag(bag, result.trajectories);
    const double write_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
    std::filesystem::remove(bag);

    const auto& c = result.counts;
    std::printf("base: %zu trajectories, %lld indexed head states, index built in %.3f s\n",
                base.size(), static_cast<long long>(index.indexedStates()), index_seconds);
    std::printf(
        "round: %lld stitches kept of %lld (no target %lld, wall %lld, step %lld), "
        "%lld transitions in %.1f s; bag written in %.2f s\n",
        static_cast<long long>(c.accepted), static_cast<long long>(c.attempted),
        static_cast<long long>(c.no_target), static_cast<long long>(c.wall),
        static_cast<long long>(c.step), static_cast<long long>(transitions), c.seconds,
        write_seconds);
    std::printf("stitches_per_s: %.2f\n", static_cast<double>(c.accepted) / c.seconds);
    std::printf("transitions_per_s: %.0f\n", static_cast<double>(transitions) / c.seconds);
    std::printf("denoise_share: %.3f\n", c.denoise_seconds / c.seconds);
    std::printf("minutes_per_1M_transition_round: %.2f\n",
                1e6 / (static_cast<double>(transitions) / (c.seconds + write_seconds)) / 60.0);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_pte_bench: " << e.what() << "\n";
    return 1;
  }
}
