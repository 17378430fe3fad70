// Prints a dataset bag's statistics and draws a sample of its trajectories:
// `hmd_dataset_stats BAG [--png out.png] [--sample 30] [--seed 0]`.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/maze_plot.h"
#include "hmd_sim/return_stats.h"
#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scene_spec.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv, {"png", "sample", "seed"});
    if (args.positional().size() != 1) {
      throw std::invalid_argument("usage: hmd_dataset_stats BAG [--png FILE] [--sample N]");
    }
    const std::string bag = args.positional().front();
    const auto records = readDatasetBag(bag);
    if (sceneFamily(records.front().scene) != "maze2d") {
      const ReturnStats stats =
          computeReturnStats(records, makeEnv(records.front().scene)->referenceScores());
      std::cout << bag << "\n" << formatReturnStats(stats);
      if (args.has("png")) {
        const std::string title =
            std::filesystem::path(bag).filename().string() + ": " +
            std::to_string(stats.trajectories) + (stats.segments ? " segments" : " episodes") +
            (stats.segments ? std::string()
                            : ", mean normalized return " +
                                  std::to_string(stats.mean_normalized).substr(0, 5));
        plotReturnStats(stats, title, args.text("png", ""));
        std::cout << "wrote " << args.text("png", "") << "\n";
      }
      return 0;
    }
    const SceneSpec spec = loadSceneSpec(records.front().scene);
    const DatasetStats stats = computeDatasetStats(records, spec.layout);
    std::cout << bag << " (" << spec.name << ")\n" << formatDatasetStats(stats);
    if (args.has("png")) {
      const auto sample = static_cast<size_t>(args.integer("sample", 30, 1, 100000));
      std::vector<size_t> order(records.size());
      std::iota(order.begin(), order.end(), 0);
      std::mt19937_64 rng(args.unsignedInteger("seed", 0));
      std::shuffle(order.begin(), order.end(), rng);
      order.resize(std::min(sample, order.size()));
      MazePlot plot(spec.layout);
      for (size_t i = 0; i < order.size(); ++i) {
        plot.drawTrajectory(records[order[i]], MazePlot::palette(static_cast<int>(i)));
      }
      char title[200];
      std::snprintf(title, sizeof(title),
                    "%s: %lld trajectories, mean length %.0f, coverage %.1f%%", spec.name.c_str(),
                    static_cast<long long>(stats.trajectories), stats.mean_length,
                    100.0 * stats.coverage);
      plot.drawTitle(title);
      plot.save(args.text("png", ""));
      std::cout << "wrote " << args.text("png", "") << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_dataset_stats: " << e.what() << "\n";
    return 1;
  }
}
