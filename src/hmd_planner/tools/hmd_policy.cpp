// Trains a SAC policy on a locomotion scene, resumably:
// `hmd_policy --scene hopper|walker2d --out DIR [--steps 1000000] [--stage-steps N] [--seed 0]
//  [--threads 1] [--random-steps 10000] [--eval-every 10000] [--eval-episodes 5]
//  [--checkpoint-every 50000] [--batch 256] [--buffer 1000000]`.
// Rerunning the same command on the same DIR continues from its last checkpoint; --stage-steps
// stops this invocation after that many more steps (at an episode end, checkpointed), so a long
// run can go in stages of a bounded wall time.
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "hmd_planner/rl/sac_trainer.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/scene_registry.h"

namespace {

std::string formatDuration(double seconds) {
  const auto s = static_cast<long long>(seconds);
  char text[32];
  std::snprintf(text, sizeof(text), "%lldh%02lldm%02llds", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(
        argc, argv,
        {"scene", "out", "steps", "stage-steps", "seed", "threads", "random-steps", "eval-every",
         "eval-episodes", "checkpoint-every", "batch", "buffer"});
    const std::string scene = args.requiredText("scene");
    if (hmd_sim::sceneFamily(scene) != "locomotion") {
      throw std::invalid_argument(
          "--scene: SAC trains locomotion scenes (hopper, walker2d), got '" + scene + "'");
    }
    SacTrainerConfig config;
    config.total_steps = args.integer("steps", config.total_steps, 1, int64_t{1} << 40);
    config.seed = args.unsignedInteger("seed", 0);
    config.random_steps = args.integer("random-steps", config.random_steps, 0, int64_t{1} << 40);
    config.eval_every = args.integer("eval-every", config.eval_every, 1, int64_t{1} << 40);
    config.eval_episodes =
        static_cast<int>(args.integer("eval-episodes", config.eval_episodes, 1, 1000));
    config.checkpoint_every =
        args.integer("checkpoint-every", config.checkpoint_every, 1, int64_t{1} << 40);
    config.batch = static_cast<int>(args.integer("batch", config.batch, 1, 1 << 16));
    config.buffer_capacity = args.integer("buffer", config.buffer_capacity, 1, int64_t{1} << 32);
    const int threads = static_cast<int>(args.integer("threads", 1, 1, 64));
    torch::set_num_threads(threads);
    torch::set_num_interop_threads(1);

    SacTrainer trainer([scene] { return hmd_sim::makeEnv(scene); }, config,
                       args.requiredText("out"));
    const int64_t stage = args.integer("stage-steps", config.total_steps, 1, int64_t{1} << 40);
    const int64_t stop_at = std::min(config.total_steps, trainer.step() + stage);
    std::printf("sac %s: step %lld of %lld, this stage to %lld, %d thread(s), out %s\n",
                scene.c_str(), static_cast<long long>(trainer.step()),
                static_cast<long long>(config.total_steps), static_cast<long long>(stop_at),
                threads, args.requiredText("out").c_str());
    std::fflush(stdout);
    trainer.run(stop_at, [&](const SacProgress& p) {
      // The last episode runs past the stage's end: no negative ETA.
      const double eta = p.steps_per_second > 0 && p.step < p.total
                             ? static_cast<double>(p.total - p.step) / p.steps_per_second
                             : 0.0;
      std::printf(
          "\rsac %s: step %lld/%lld (%.1f%%) %.0f steps/s, ETA %s, episodes %lld, "
          "last eval return %.1f (score %.1f)   ",
          scene.c_str(), static_cast<long long>(p.step), static_cast<long long>(p.total),
          100.0 * static_cast<double>(p.step) / static_cast<double>(p.total), p.steps_per_second,
          formatDuration(eta).c_str(), static_cast<long long>(p.episodes), p.last_eval_return,
          p.last_eval_score);
      std::fflush(stdout);
    });
    std::printf("\nsac %s: stage done at step %lld (checkpointed); rerun to continue\n",
                scene.c_str(), static_cast<long long>(trainer.step()));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_policy: %s\n", e.what());
    return 1;
  }
}
