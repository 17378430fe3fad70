// Locomotion datasets as D4RL defines them, from our own SAC policies:
// `hmd_collect_policy --scene hopper|walker2d --kind KIND --out BAG [--n 1000000] [--seed 0]
//  [--threads 2] [--actor FILE] [--policies DIR] [--buffer FILE] [--segment 10]`
// KIND: random (uniform actions), medium, expert (the committed actor DIR/<scene>-<kind>/actor.pt,
// actions sampled as D4RL's), medium-replay (the SAC run's replay buffer up to the medium actor's
// step, read from --buffer), medium-expert (medium then expert, N each); a `-segments` suffix (or
// --segment L) cuts every episode into non-overlapping 10-step segments (the extendable split).
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "hmd_planner/rl/policy_collector.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/episode_segments.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/return_stats.h"
#include "hmd_sim/scene_registry.h"

namespace {

using hmd_sim::TrajectoryRecord;

//! The committed policy's provenance: the SAC step its actor comes from.
int64_t policyStep(const std::string& policy_dir) {
  const std::string file = policy_dir + "/policy.yaml";
  try {
    return YAML::LoadFile(file)["step"].as<int64_t>();
  } catch (const std::exception& e) {
    throw std::invalid_argument(file + ": cannot read field 'step' (" + e.what() + ")");
  }
}

std::vector<TrajectoryRecord> collectWith(const hmd_planner::PolicyCollectConfig& config,
                                          const std::string& label) {
  hmd_sim::ProgressLine line(std::cout, label, config.transitions, "steps");
  auto records = hmd_planner::collectPolicyEpisodes(config, [&](int64_t n) { line.update(n); });
  line.finish(config.transitions);
  return records;
}

void append(std::vector<TrajectoryRecord>& into, std::vector<TrajectoryRecord> more) {
  for (auto& record : more) {
    record.id = into.size();
    into.push_back(std::move(record));
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(
        argc, argv,
        {"scene", "kind", "out", "n", "seed", "threads", "actor", "policies", "buffer", "segment"});
    const std::string scene = args.requiredText("scene");
    if (hmd_sim::sceneFamily(scene) != "locomotion") {
      throw std::invalid_argument("--scene: expected hopper or walker2d, got '" + scene + "'");
    }
    std::string kind = args.requiredText("kind");
    int segment = static_cast<int>(args.integer("segment", 0, 0, 100000));
    const std::string suffix = "-segments";
    if (kind.size() > suffix.size() &&
        kind.compare(kind.size() - suffix.size(), suffix.size(), suffix) == 0) {
      kind.resize(kind.size() - suffix.size());
      if (segment == 0) segment = 10;
    }
    const std::string policies = args.text("policies", HMD_POLICY_DIR);
    PolicyCollectConfig config;
    config.scene = scene;
    config.transitions = args.integer("n", 1000000, 1, int64_t{1} << 36);
    config.seed = args.unsignedInteger("seed", 0);
    config.threads = static_cast<int>(args.integer("threads", 2, 1, 64));
    torch::set_num_threads(1);
    const auto actorOf = [&](const std::string& which) {
      return args.has("actor") ? args.text("actor", "")
                               : policies + "/" + scene + "-" + which + "/actor.pt";
    };

    std::vector<TrajectoryRecord> records;
    if (kind == "random") {
      records = collectWith(config, "random");
    } else if (kind == "medium" || kind == "expert") {
      config.actor_file = actorOf(kind);
      records = collectWith(config, kind);
    } else if (kind == "medium-expert") {
      config.actor_file = policies + "/" + scene + "-medium/actor.pt";
      records = collectWith(config, "medium");
      config.actor_file = policies + "/" + scene + "-expert/actor.pt";
      config.seed += 1;
      append(records, collectWith(config, "expert"));
    } else if (kind == "medium-replay") {
      const int64_t upto = policyStep(policies + "/" + scene + "-medium");
      const std::string file =
          args.text("buffer", "data/policies/" + scene + "-sac/checkpoint/buffer.bin");
      const auto env = hmd_sim::makeEnv(scene);
      ReplayBuffer buffer(1000000, env->obsDim(), env->actionDim(), env->stateDim());
      buffer.load(file);
      records = episodesFromReplayBuffer(buffer, upto, scene, config.seed);
      std::printf("medium-replay: the first %lld transitions of %s\n", static_cast<long long>(upto),
                  file.c_str());
    } else {
      throw std::invalid_argument(
          "--kind: expected random, medium, medium-replay, expert or medium-expert (optionally "
          "with -segments), got '" +
          args.requiredText("kind") + "'");
    }
    if (segment > 0) records = hmd_sim::splitIntoSegments(records, segment);

    const hmd_sim::ReturnStats stats =
        hmd_sim::computeReturnStats(records, hmd_sim::makeEnv(scene)->referenceScores());
    std::printf("%s %s%s: %lld trajectories, %lld steps, mean length %.1f, %lld terminated\n",
                scene.c_str(), kind.c_str(), segment > 0 ? " segments" : "",
                static_cast<long long>(stats.trajectories), static_cast<long long>(stats.steps),
                stats.mean_length, static_cast<long long>(stats.terminated));
    if (segment == 0) {
      std::printf("mean episode return %.1f, normalized %.1f\n", stats.mean_return,
                  stats.mean_normalized);
    }
    const std::string out = args.requiredText("out");
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    hmd_sim::writeDatasetBag(out, records);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_collect_policy: %s\n", e.what());
    return 1;
  }
}
