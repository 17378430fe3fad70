// Collects an expert Maze2D dataset into a rosbag: `hmd_collect --scene maze2d-large --kind base
// --n 1000000 --seed 0 --out d0.bag`.
#include <iostream>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scenes/maze2d/collector.h"
#include "hmd_sim/scenes/maze2d/maze2d_spec.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv,
                       {"scene", "kind", "n", "seed", "out", "threads", "noise", "min-length",
                        "max-length", "max-cells"});
    CollectConfig config;
    config.scene = args.text("scene", config.scene);
    const Maze2dSpec spec = loadMaze2dSpec(config.scene);  // fails early on an unknown scene
    config.kind = parseCollectKind(args.text("kind", "base"));
    config.transitions = args.integer("n", config.transitions, 1, 1'000'000'000);
    config.seed = args.unsignedInteger("seed", 0);
    config.threads = static_cast<int>(args.integer("threads", 2, 1, 256));
    config.action_noise = args.real("noise", 0.0, 0.0, 10.0);
    config.base_min_length = static_cast<int>(args.integer("min-length", 130, 1, 100000));
    config.base_max_length = static_cast<int>(args.integer("max-length", 160, 1, 100000));
    config.base_max_cells = static_cast<int>(args.integer("max-cells", 5, 1, 100000));
    const std::string out = args.requiredText("out");

    std::cout << "collecting " << toString(config.kind) << " data on " << config.scene << ", "
              << config.transitions << " transitions, seed " << config.seed << "\n";
    ProgressLine line(std::cout, "collect", config.transitions, "steps");
    const auto records = collect(config, [&](int64_t done) { line.update(done); });
    int64_t total = 0;
    for (const auto& r : records) total += r.length();
    line.finish(total);
    const double collect_seconds = line.elapsedSeconds();
    writeDatasetBag(out, records);
    const DatasetStats stats = computeDatasetStats(records, nullptr);
    std::cout << "collected in " << collect_seconds << " s: " << stats.trajectories
              << " trajectories, mean length " << stats.mean_length << "; wrote " << out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_collect: " << e.what() << "\n";
    return 1;
  }
}
