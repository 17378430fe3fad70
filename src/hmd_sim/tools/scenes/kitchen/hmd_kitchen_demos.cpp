// Measures the scripted Kitchen demonstrator: every subtask alone from the start pose, with D4RL's
// observation noise, `--tries` times each (seeds 0..tries-1), and prints the share that ends done.
//   hmd_kitchen_demos --tries 30 [--subtasks microwave,kettle] [--out docs/kitchen-demos.json]
#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "hmd_sim/cli_args.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scenes/kitchen/kitchen_demonstrator.h"
#include "hmd_sim/text_file.h"
#include "hmd_sim/worker_pool.h"

int main(int argc, char** argv) {
  using namespace hmd_sim;
  try {
    const CliArgs args(argc, argv, {"tries", "subtasks", "threads", "out"});
    const int tries = static_cast<int>(args.integer("tries", 30, 1, 100000));
    const int threads = static_cast<int>(args.integer("threads", 2, 1, 64));
    const std::vector<std::string> subtasks =
        args.has("subtasks") ? args.requiredList("subtasks") : KitchenDemonstrator::subtasks();
    const KitchenSpec spec = loadKitchenSpec("kitchen");
    for (const auto& subtask : subtasks) spec.subtask(subtask);  // refuses unknown names early

    struct Tally {
      int done = 0;
      int64_t steps = 0;
    };
    std::map<std::string, Tally> tallies;
    std::mutex mutex;
    const int total = tries * static_cast<int>(subtasks.size());
    ProgressLine line(std::cout, "demonstrations", total, "tries");
    std::atomic<int> next{0};
    std::atomic<int> finished{0};
    runWorkers(threads, [&](int /*worker*/) {
      KitchenEnv env(spec);
      env.setTerminateWhenDone(false);
      for (int k = next++; k < total; k = next++) {
        const std::string& subtask = subtasks[static_cast<size_t>(k / tries)];
        const uint64_t seed = static_cast<uint64_t>(k % tries);
        ResetRequest request;
        request.seed = seed;
        env.reset(request);
        KitchenDemonstrator demonstrator(env, KitchenDemoStyle{}, seed + 100);
        TrajectoryRecord record;
        const bool done = demonstrator.run({subtask}, record).front();
        std::lock_guard<std::mutex> lock(mutex);
        tallies[subtask].done += done;
        tallies[subtask].steps += record.length();
        line.update(++finished);
      }
    });
    line.finish(total);

    std::ostringstream json;
    json << "{\n  \"tries\": " << tries << ",\n  \"subtasks\": {";
    std::printf("%-14s %8s %11s\n", "subtask", "done", "mean steps");
    for (size_t i = 0; i < subtasks.size(); ++i) {
      const Tally& tally = tallies[subtasks[i]];
      const double rate = 100.0 * tally.done / tries;
      const double steps = static_cast<double>(tally.steps) / tries;
      std::printf("%-14s %7.0f%% %11.0f\n", subtasks[i].c_str(), rate, steps);
      json << (i ? "," : "") << "\n    \"" << subtasks[i] << "\": {\"done_percent\": " << rate
           << ", \"mean_steps\": " << steps << "}";
    }
    json << "\n  }\n}\n";
    if (args.has("out")) {
      writeTextAtomically(args.requiredText("out"), json.str());
      std::printf("wrote %s\n", args.requiredText("out").c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_kitchen_demos: %s\n", e.what());
    return 1;
  }
}
