// Prints a dataset bag's statistics in its scene's terms (SceneAdapter::describeDataset) and draws
// it: `hmd_dataset_stats BAG [--png out.png] [--sample 30] [--seed 0]`.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scene_registry.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv, {"png", "sample", "seed"});
    if (args.positional().size() != 1) {
      throw std::invalid_argument("usage: hmd_dataset_stats BAG [--png FILE] [--sample N]");
    }
    const std::string bag = args.positional().front();
    const auto records = readDatasetBag(bag);
    if (records.empty()) throw std::invalid_argument(bag + ": the bag holds no trajectories");
    const auto scene = makeSceneAdapter(records.front().scene);
    std::cout << bag << " (" << scene->scene() << ")\n" << scene->describeDataset(records);
    if (args.has("png")) {
      DatasetPicture picture;
      picture.title = std::filesystem::path(bag).filename().string();
      picture.sample = static_cast<int>(args.integer("sample", picture.sample, 1, 100000));
      picture.seed = args.unsignedInteger("seed", 0);
      scene->plotDataset(records, picture, args.text("png", ""));
      std::cout << "wrote " << args.text("png", "") << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_dataset_stats: " << e.what() << "\n";
    return 1;
  }
}
