// Collects a Kitchen dataset the way D4RL made its three: one pool of scripted demonstrations,
// each a sequence of four subtasks, relabelled for the kind's task set; `-segments` cuts every
// demonstration into 10-step pieces (the extendable split).
//   hmd_collect_kitchen --kind partial|mixed|complete[-segments] --n 137000 --seed 0 --out x.bag
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/episode_segments.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scenes/kitchen/kitchen_adapter.h"
#include "hmd_sim/scenes/kitchen/kitchen_dataset.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv, {"scene", "kind", "n", "seed", "threads", "out"});
    const std::string scene = args.text("scene", "kitchen");
    const KitchenSpec spec = loadKitchenSpec(scene);
    std::string kind = args.requiredText("kind");
    int segment = 0;
    const std::string suffix = "-segments";
    if (kind.size() > suffix.size() &&
        kind.compare(kind.size() - suffix.size(), suffix.size(), suffix) == 0) {
      kind.resize(kind.size() - suffix.size());
      segment = 10;
    }
    if (kind != "partial" && kind != "mixed" && kind != "complete") {
      throw std::invalid_argument("--kind: expected partial, mixed or complete (optionally with " +
                                  suffix + "), got '" + args.requiredText("kind") + "'");
    }
    KitchenPoolConfig config;
    config.transitions = args.integer("n", 137'000, 1, int64_t{1} << 36);
    config.seed = args.unsignedInteger("seed", 0);
    config.threads = static_cast<int>(args.integer("threads", 2, 1, 64));
    const std::string out = args.requiredText("out");

    std::cout << "collecting the kitchen pool: " << config.transitions << " transitions, seed "
              << config.seed << ", " << config.threads << " threads\n";
    ProgressLine line(std::cout, "pool", config.transitions, "steps");
    const std::vector<KitchenDemo> pool =
        collectKitchenPool(config, [&](int64_t steps) { line.update(steps); });
    int64_t steps = 0;
    for (const auto& demo : pool) steps += demo.record.length();
    line.finish(steps);
    std::vector<TrajectoryRecord> records = kitchenDataset(pool, kind, spec);
    const KitchenAdapter adapter(spec);
    std::cout << kind << ": " << records.size() << " of " << pool.size() << " demonstrations\n"
              << adapter.describeDataset(records);
    if (segment > 0) {
      records = splitIntoSegments(records, segment);
      std::cout << "cut into " << records.size() << " segments of " << segment << " steps\n";
    }
    if (std::filesystem::path(out).has_parent_path()) {
      std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    }
    writeDatasetBag(out, records);
    std::cout << "wrote " << out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_collect_kitchen: " << e.what() << "\n";
    return 1;
  }
}
