// Planning speed on maze2d-large, measured in one run on this machine: a full dense plan from
// Diffuser with its original protocol (H 384, 256 DDPM steps), HD (jump 15, DDIM) and the
// HM-Diffuser (DDIM), plus HM-Diffuser's replanning decision rate (first window of each level)
// at the full step count and at `--replan-steps` DDIM steps per level (the closed-loop setting;
// its scores come from `hmd_eval --replan-every N --replan-steps K`, docs/results-maze2d-large.md,
// Measurements). Networks are untrained with the shipped shapes: speed depends on the weights
// only through their storage. Every planner runs on LibTorch's eager forward and on the shipped
// default (auto: the lean U-Net forward for small batches), the latter with float32 weights (as
// the standard maze2d-large-hmd ships) and with them rounded to float16 (as hmd_pack_model
// packs the extendable tables' models, which the lean path then reads as halves).
// `hmd_planner_bench [--repeats N] [--steps 10]
// [--eta 1] [--replan-steps 2] [--warm-start-noise 0.5] [--threads 1]`; prints
// `speedup_vs_diffuser: <x>`, `replan_hz: <y>` and `replan_hz_warm: <z>` (the same decision
// warm-started from the previous one 26 steps on, that share of the schedule run again).
#include <cstdio>
#include <string>

#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/scene_registry.h"
#include "plan_timing.h"

namespace {

using namespace hmd_planner;

DiffusionModel untrained(const UNetConfig& unet, const DiffusionConfig& diffusion,
                         const WindowSpec& window, int obs_dim, int action_dim, InferencePath path,
                         bool float16_weights) {
  DiffusionModel model;
  model.header = {
      "memory",
      "diffusion",
      "maze2d-large",
      obs_dim,
      action_dim,
      Normalizer::fit(Normalizer::Kind::kLimits, torch::rand({64, obs_dim + action_dim}) * 10)};
  model.levels = {{unet.num_levels > 0 ? 1 : 0, window, {}}};
  torch::manual_seed(0);
  TemporalUNet net(unet);
  net->eval();
  if (float16_weights) roundParametersToFloat16(*net);
  model.diffusion = std::make_unique<GaussianDiffusion>(net, diffusion);
  model.diffusion->setInferencePath(path);
  return model;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const hmd_sim::CliArgs args(
        argc, argv, {"repeats", "steps", "eta", "replan-steps", "threads", "warm-start-noise"});
    const int repeats = static_cast<int>(args.integer("repeats", 5, 1, 1000));
    const int steps = static_cast<int>(args.integer("steps", 10, 1, 256));
    const int replan_steps = static_cast<int>(args.integer("replan-steps", 2, 1, 256));
    const double warm_start_noise = args.real("warm-start-noise", 0.5, 0.01, 1.0);
    // One thread: at these batch sizes a second OpenMP thread costs more than it gives here.
    torch::set_num_threads(static_cast<int>(args.integer("threads", 1, 1, 64)));
    const auto scene = hmd_sim::makeSceneAdapter("maze2d-large");
    // eta 1 is the shipped planners' setting (docs/results-maze2d-large.md, "Shipped model").
    const SamplerSettings ddim{"ddim", steps, args.real("eta", 1.0, 0.0, 1.0)};
    PlanRequest request;
    request.start = Eigen::Vector4d(1.0, 1.0, 0.0, 0.0);
    request.goal = Eigen::Vector2d(7.0, 9.0);

    struct Times {
      double diffuser, hd, hmd, replan_full, replan, replan_warm;
    };
    // Every planner on one U-Net forward: LibTorch eager, or the shipped default (auto: the
    // lean path for small batches, gaussian_diffusion.h).
    auto measure = [&](InferencePath path, bool float16_weights) {
      FlatPlanner diffuser(scene,
                           untrained({6, 32, {1, 4, 8}, 5, 0}, {256, false, true, 2, 1.0},
                                     {384, 1, true}, 4, 2, path, float16_weights),
                           {"ddpm", 256, 0.0}, 1);
      HierarchicalPlanner hd(scene,
                             untrained({4, 32, {1, 4, 8}, 5, 0}, {256, false, true, 0, 1.0},
                                       {28, 15, false}, 4, 2, path, float16_weights),
                             untrained({4, 32, {1, 4, 8}, 5, 0}, {256, false, true, 0, 1.0},
                                       {16, 1, false}, 4, 2, path, float16_weights),
                             std::nullopt, 15, 26, ddim, 1);
      RecursivePlanner hmd(scene,
                           untrained({4, 32, {1, 2, 4}, 5, 3}, {256, false, true, 0, 1.0},
                                     {28, 1, false}, 4, 2, path, float16_weights),
                           std::nullopt, std::nullopt, LevelLayout{{1, 5, 15}, 26, 28}, ddim, 1);
      Times times{};
      times.diffuser = secondsPerPlan(diffuser, request, 1);
      times.hd = secondsPerPlan(hd, request, repeats);
      PlanRequest top = request;
      top.level = 3;
      times.hmd = secondsPerPlan(hmd, top, repeats);
      PlanRequest replan = top;
      replan.first_segment_only = true;
      times.replan_full = secondsPerPlan(hmd, replan, repeats);
      replan.steps = replan_steps;
      times.replan = secondsPerPlan(hmd, replan, repeats * 10);
      // The closed loop's next decision, one replanning interval (26 steps) along this one.
      const PlanResult previous = hmd.plan(replan);
      replan.warm_start = {previous.levels, previous.actions, 26, warm_start_noise};
      times.replan_warm = secondsPerPlan(hmd, replan, repeats * 10);
      return times;
    };
    const Times eager = measure(InferencePath::kEager, false);
    const Times lean = measure(InferencePath::kAuto, false);
    const Times half = measure(InferencePath::kAuto, true);
    std::printf("dense maze2d-large plan, %d threads (DDIM %d steps for HD and HMD), seconds:\n",
                torch::get_num_threads(), steps);
    std::printf(
        "                                                   eager      auto      auto, fp16 "
        "weights\n");
    auto row = [](const std::string& name, double e, double l, double h) {
      std::printf("  %-48s %8.4f  %8.4f  %8.4f\n", name.c_str(), e, l, h);
    };
    row("diffuser (H 384, 256 DDPM steps, 3.68M params)", eager.diffuser, lean.diffuser,
        half.diffuser);
    row("hd (jump 15, two 3.68M-param U-Nets)", eager.hd, lean.hd, half.hd);
    row("hmd (levels 1/5/15, one 1.0M-param U-Net)", eager.hmd, lean.hmd, half.hmd);
    row("hmd replanning decision (first window/level)", eager.replan_full, lean.replan_full,
        half.replan_full);
    row("the same with DDIM " + std::to_string(replan_steps) + " steps per level", eager.replan,
        lean.replan, half.replan);
    char warm_label[64];
    std::snprintf(warm_label, sizeof(warm_label), "the same warm-started, %.2f of the schedule",
                  warm_start_noise);
    row(warm_label, eager.replan_warm, lean.replan_warm, half.replan_warm);
    // The headline ratios: the shipped HM-Diffuser (auto) against Diffuser's protocol as its
    // reference implementation runs it (LibTorch eager), then both on the lean path.
    std::printf("speedup_vs_diffuser: %.1f\n", eager.diffuser / lean.hmd);
    std::printf("speedup_vs_diffuser_fp16_weights: %.1f\n", eager.diffuser / half.hmd);
    std::printf("speedup_vs_diffuser_both_lean: %.1f\n", lean.diffuser / lean.hmd);
    std::printf("speedup_vs_diffuser_both_eager: %.1f\n", eager.diffuser / eager.hmd);
    std::printf("speedup_hd_vs_diffuser: %.1f\n", eager.diffuser / eager.hd);
    std::printf("replan_hz_full_steps: %.1f\n", 1.0 / lean.replan_full);
    std::printf("replan_hz: %.1f\n", 1.0 / lean.replan);
    std::printf("replan_hz_fp16_weights: %.1f\n", 1.0 / half.replan);
    std::printf("replan_hz_eager: %.1f\n", 1.0 / eager.replan);
    std::printf("replan_hz_warm: %.1f\n", 1.0 / lean.replan_warm);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_planner_bench: %s\n", e.what());
    return 1;
  }
}
