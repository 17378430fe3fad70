// Trains one network from a recipe:
//   hmd_train --config FILE.yaml [--resume | --from-model DIR] [--steps N] [--out DIR]
// --resume continues out's checkpoint exactly; --from-model continues a trained model directory
// (e.g. committed float16 weights of an earlier stage) with a fresh optimiser. Prints a
// progress line (step rate, loss, ETA) and writes the model directory named by `out`.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/training/continuous_join.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_planner/training/training_recipe.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/scene_registry.h"

namespace {

std::string gitCommit() {
  const std::string command =
      std::string("git -C ") + HMD_SOURCE_DIR + " rev-parse --short HEAD 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "unknown";
  char buffer[64] = {0};
  const bool ok = std::fgets(buffer, sizeof(buffer), pipe) != nullptr;
  pclose(pipe);
  std::string commit = ok ? buffer : "unknown";
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(argc, argv, {"config", "steps", "out", "from-model"}, {"resume"});
    const std::string config_path = args.requiredText("config");
    TrainingRecipe recipe = loadTrainingRecipe(config_path);
    recipe.out = args.text("out", recipe.out);
    recipe.trainer.steps = args.integer("steps", recipe.trainer.steps, 1, int64_t{1} << 40);
    const bool resume = args.isSet("resume");
    const std::string from_model = args.text("from-model", "");
    if (resume && !from_model.empty()) {
      throw std::invalid_argument(
          "--resume and --from-model both given: expected one (--resume continues out's "
          "checkpoint, --from-model a trained model directory)");
    }
    if (!resume && std::filesystem::exists(recipe.out + "/checkpoint")) {
      throw std::invalid_argument(recipe.out +
                                  " already holds a checkpoint: pass --resume to continue it, "
                                  "or choose another out");
    }
    // Each rank draws its own batches (the trainer offsets its generator by the rank) and the
    // trainer averages the initial weights.
    const DataParallelConfig parallel = DataParallelConfig::fromEnvironment();
    std::cout << "loading " << recipe.datasets.size() << " dataset bag(s)\n";
    auto records = TrajectoryDataset::readBags(recipe.datasets);
    if (recipe.join_trajectories && !records.empty()) {
      const auto scene = hmd_sim::makeSceneAdapter(records.front().scene);
      if (scene->continuationGap() <= 0.0) {
        throw std::invalid_argument(config_path + ": field 'join_trajectories' is true, but " +
                                    scene->scene() +
                                    "'s trajectories never continue one another (episodes end "
                                    "by termination or time limit): expected false");
      }
      records = joinContinuous(std::move(records), scene->continuationGap(), scene->reachDims());
    }
    const TrajectoryDataset dataset(records, recipe.normalizer);
    std::cout << dataset.trajectories() << " trajectories, " << dataset.transitions()
              << " transitions (" << dataset.scene() << ")\n";
    auto objective = makeObjective(recipe, dataset, config_path);
    if (const auto* diffusion = dynamic_cast<const DiffusionObjective*>(objective.get())) {
      for (const auto& line : levelWindowReport(*diffusion)) std::cout << line << "\n";
    }
    Trainer trainer(
        *objective, dataset.normalizer(), recipe.trainer,
        {dataset.scene(), dataset.obsDim(), dataset.actionDim(), recipe.datasets, gitCommit()},
        recipe.out, parallel);
    std::optional<PlanValidityProbe> probe;
    if (recipe.validity) {
      auto* diffusion = dynamic_cast<DiffusionObjective*>(objective.get());
      // Refuse a layout the network cannot plan now, not at the first checkpoint.
      const int levels = diffusion->diffusion().model()->config().num_levels;
      if (levels != recipe.validity->layout.levels()) {
        throw std::invalid_argument(config_path + ": field 'validity.strides' has " +
                                    std::to_string(recipe.validity->layout.levels()) +
                                    " levels, network.unet.num_levels is " +
                                    std::to_string(levels));
      }
      probe.emplace(hmd_sim::makeSceneAdapter(dataset.scene()), *recipe.validity,
                    ModelHeader{recipe.out, "diffusion", dataset.scene(), dataset.obsDim(),
                                dataset.actionDim(), dataset.normalizer()},
                    diffusion->diffusion().config());
      trainer.setProbe(
          [&](const std::shared_ptr<torch::nn::Module>& ema) { return probe->measure(ema); });
    }
    if (!from_model.empty()) {
      trainer.startFromModel(from_model);
      std::cout << "continuing " << from_model << " from step " << trainer.step()
                << " with a fresh optimiser\n";
    }
    trainer.run(resume, [&](const TrainLogRow& row) {
      const double eta =
          row.steps_per_second > 0
              ? static_cast<double>(recipe.trainer.steps - row.step) / row.steps_per_second
              : 0.0;
      std::printf("\rstep %lld/%lld  loss %.5f  %.1f steps/s  ETA %.0f s",
                  static_cast<long long>(row.step), static_cast<long long>(recipe.trainer.steps),
                  row.loss, row.steps_per_second, eta);
      if (!trainer.validity().empty()) {
        std::printf("  valid plans %.0f%% (step %lld)",
                    100.0 * trainer.validity().back().valid_share,
                    static_cast<long long>(trainer.validity().back().step));
      }
      std::printf("   ");
      std::fflush(stdout);
    });
    std::printf("\nwrote %s (config.yaml, weights.pt, train_log.csv%s)\n", recipe.out.c_str(),
                probe ? ", plan_validity.csv" : "");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_train: " << e.what() << "\n";
    return 1;
  }
}
