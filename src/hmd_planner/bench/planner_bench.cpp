// Planning speed on maze2d-large, measured in one run on this machine: a full dense plan from
// Diffuser with its original protocol (H 384, 256 DDPM steps), HD (jump 15, DDIM) and the
// HM-Diffuser (DDIM), plus HM-Diffuser's replanning decision rate (first window of each level)
// at the full step count and at `--replan-steps` DDIM steps per level (the closed-loop setting;
// its scores come from `hmd_eval --replan-every N --replan-steps K`, docs/results-maze2d-large.md,
// Measurements). Networks are untrained with the shipped shapes: speed does not depend on the
// weights. `hmd_planner_bench [--repeats N] [--steps 10] [--eta 1] [--replan-steps 2] [--threads
// 1]`; prints `speedup_vs_diffuser: <x>` and `replan_hz: <y>`.
#include <chrono>
#include <cstdio>

#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/scene_registry.h"

namespace {

using namespace hmd_planner;

DiffusionModel untrained(const UNetConfig& unet, const DiffusionConfig& diffusion,
                         const WindowSpec& window, int obs_dim, int action_dim) {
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
  model.diffusion = std::make_unique<GaussianDiffusion>(net, diffusion);
  return model;
}

double secondsPerPlan(Planner& planner, PlanRequest request, int repeats) {
  planner.plan(request);  // warm-up: first-touch allocations
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    request.seed = static_cast<uint64_t>(i);
    planner.plan(request);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const hmd_sim::CliArgs args(argc, argv, {"repeats", "steps", "eta", "replan-steps", "threads"});
    const int repeats = static_cast<int>(args.integer("repeats", 5, 1, 1000));
    const int steps = static_cast<int>(args.integer("steps", 10, 1, 256));
    const int replan_steps = static_cast<int>(args.integer("replan-steps", 2, 1, 256));
    // One thread: at these batch sizes a second OpenMP thread costs more than it gives here.
    torch::set_num_threads(static_cast<int>(args.integer("threads", 1, 1, 64)));
    const auto scene = hmd_sim::makeSceneAdapter("maze2d-large");
    // eta 1 is the shipped planners' setting (docs/results-maze2d-large.md, "Shipped model").
    const SamplerSettings ddim{"ddim", steps, args.real("eta", 1.0, 0.0, 1.0)};
    PlanRequest request;
    request.start = Eigen::Vector4d(1.0, 1.0, 0.0, 0.0);
    request.goal = Eigen::Vector2d(7.0, 9.0);

    FlatPlanner diffuser(
        scene,
        untrained({6, 32, {1, 4, 8}, 5, 0}, {256, false, true, 2, 1.0}, {384, 1, true}, 4, 2),
        {"ddpm", 256, 0.0}, 1);
    HierarchicalPlanner hd(
        scene,
        untrained({4, 32, {1, 4, 8}, 5, 0}, {256, false, true, 0, 1.0}, {28, 15, false}, 4, 2),
        untrained({4, 32, {1, 4, 8}, 5, 0}, {256, false, true, 0, 1.0}, {16, 1, false}, 4, 2),
        std::nullopt, 15, 26, ddim, 1);
    RecursivePlanner hmd(
        scene,
        untrained({4, 32, {1, 2, 4}, 5, 3}, {256, false, true, 0, 1.0}, {28, 1, false}, 4, 2),
        std::nullopt, std::nullopt, LevelLayout{{1, 5, 15}, 26, 28}, ddim, 1);

    const double t_diffuser = secondsPerPlan(diffuser, request, 1);
    const double t_hd = secondsPerPlan(hd, request, repeats);
    PlanRequest top = request;
    top.level = 3;
    const double t_hmd = secondsPerPlan(hmd, top, repeats);
    PlanRequest replan = top;
    replan.first_segment_only = true;
    const double t_replan_full = secondsPerPlan(hmd, replan, repeats);
    replan.steps = replan_steps;
    const double t_replan = secondsPerPlan(hmd, replan, repeats * 10);
    std::printf("dense maze2d-large plan, %d threads (DDIM %d steps for HD and HMD):\n",
                torch::get_num_threads(), steps);
    std::printf("  diffuser (H 384, 256 DDPM steps, 3.68M params): %8.3f s\n", t_diffuser);
    std::printf("  hd (jump 15, two 3.68M-param U-Nets):          %8.3f s\n", t_hd);
    std::printf("  hmd (levels 1/5/15, one 1.0M-param U-Net):     %8.3f s\n", t_hmd);
    std::printf("  hmd replanning decision (first window/level):  %8.3f s\n", t_replan_full);
    std::printf("  the same with DDIM %d steps per level:          %8.4f s\n", replan_steps,
                t_replan);
    std::printf("speedup_vs_diffuser: %.1f\n", t_diffuser / t_hmd);
    std::printf("speedup_hd_vs_diffuser: %.1f\n", t_diffuser / t_hd);
    std::printf("replan_hz_full_steps: %.1f\n", 1.0 / t_replan_full);
    std::printf("replan_hz: %.1f\n", 1.0 / t_replan);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_planner_bench: %s\n", e.what());
    return 1;
  }
}
