// Decision rate of the return planners on hopper, measured in one run on this machine: one
// decision is what the closed loop asks for every control step (a return plan from the observed
// state, only the first window of each level refined, the most valuable candidate kept), in
// each planner's evaluation protocol with guidance on. Diffuser's own protocol is the reference:
// H 32 with actions, its hopper U-Net (base 32, mults 1, 2, 4, 8), 64 candidates, 20 DDPM steps,
// 2 guide steps. The table rows' lighter protocol (16 candidates, DDIM 5) runs for every planner
// at the shapes scripts/extendable-segments.sh trains. Networks are untrained with those shapes,
// their U-Net weights rounded to float16 as the committed models are packed (the lean path reads
// such weights as halves; otherwise speed does not depend on the weights), on the inference path
// a loaded model takes by default (auto: the lean path where it is faster). Prints
// `locomotion_decision_hz: <x>` (HM-Diffuser-X), `locomotion_speedup_vs_diffuser: <y>` and
// `locomotion_decision_hz_warm: <z>` (HM-Diffuser-X warm-started from its previous decision one
// step on, 0.4 of the schedule: DDIM 2 of 5) and `locomotion_lean_value_gradient_speedup: <w>`
// (HM-Diffuser-X with the value's gradient by autograd over the lean gradient, the default).
// `hmd_locomotion_bench [--repeats N] [--threads 1]`
#include <algorithm>
#include <cstdio>

#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/scene_registry.h"
#include "plan_timing.h"

namespace {

using namespace hmd_planner;

constexpr int kObsDim = 11;
constexpr int kActionDim = 3;

ModelHeader hopperHeader(const std::string& kind) {
  torch::manual_seed(0);
  return {"memory",
          kind,
          "hopper",
          kObsDim,
          kActionDim,
          Normalizer::fit(Normalizer::Kind::kGaussian, torch::randn({256, kObsDim + kActionDim}))};
}

DiffusionModel untrainedDiffusion(const UNetConfig& unet, std::vector<LevelWindow> levels,
                                  ConditionMode condition) {
  DiffusionModel model;
  model.header = hopperHeader("diffusion");
  model.condition = condition;
  model.levels = std::move(levels);
  TemporalUNet net(unet);
  net->eval();
  roundParametersToFloat16(*net);
  const bool actions = model.levels.front().window.include_actions;
  model.diffusion = std::make_unique<GaussianDiffusion>(
      net, DiffusionConfig{20, false, false, actions ? kActionDim : 0, actions ? 10.0 : 1.0});
  // As a loaded model's (planner.yaml's `inference: auto`); the diffusion's own default,
  // LibTorch's forward, is the one training needs, not the one evaluation runs.
  model.diffusion->setInferencePath(InferencePath::kAuto);
  return model;
}

ValueModel untrainedValue(const ValueConfig& config,
                          InferencePath inference = InferencePath::kAuto) {
  ValueModel value;
  value.header = hopperHeader("value");
  value.value = ValueFunction(config);
  value.value->eval();
  value.n_steps = 20;
  value.inference = inference;
  if (inference != InferencePath::kEager) {
    value.lean = std::make_shared<const LeanValueGradient>(*value.value);
  }
  return value;
}

HeadModel untrainedInverseDynamics() {
  HeadModel head;
  head.header = hopperHeader("inverse_dynamics");
  head.mlp = Mlp(MlpConfig{2 * kObsDim, {256, 256}, kActionDim});
  head.mlp->eval();
  return head;
}

// Mean seconds per replanning decision (see the top of the file) over `repeats` seeds.
double secondsPerDecision(Planner& planner, int candidates, const char* sampler, int steps,
                          int repeats, double warm_start_noise = 0.0) {
  PlanRequest request;
  request.objective = "return";
  request.start = Eigen::VectorXd::Zero(kObsDim);
  request.start(0) = 1.25;  // a hopper's reset torso height
  request.first_segment_only = true;
  request.candidates = candidates;
  request.sampler = sampler;
  request.steps = steps;
  if (warm_start_noise > 0.0) {
    const PlanResult previous = planner.plan(request);
    request.warm_start = {previous.levels, previous.actions, 1, warm_start_noise};
  }
  return secondsPerPlan(planner, request, repeats);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const hmd_sim::CliArgs args(argc, argv, {"repeats", "threads"});
    const int repeats = static_cast<int>(args.integer("repeats", 20, 1, 10000));
    // One thread: at these batch sizes a second OpenMP thread costs more than it gives here,
    // and an evaluation runs one episode per core.
    torch::set_num_threads(static_cast<int>(args.integer("threads", 1, 1, 64)));
    const auto scene = hmd_sim::makeSceneAdapter("hopper");
    const GuideSettings guide{};  // Diffuser's locomotion guide: scale 0.1, 2 steps, t_stopgrad 2
    const UNetConfig shared_unet{kObsDim, 32, {1, 2, 4}, 5, 0};
    auto flat = [&](const UNetConfig& unet, int horizon, const ValueConfig& value) {
      return FlatPlanner(scene,
                         untrainedDiffusion(unet, {{0, WindowSpec{horizon, 1, true}, {{0}}}},
                                            ConditionMode::kStart),
                         {"ddpm", 20, 0.0}, 64, untrainedValue(value), guide);
    };
    const int transition = kObsDim + kActionDim;
    UNetConfig diffuser_unet{transition, 32, {1, 2, 4, 8}, 5, 0};
    FlatPlanner diffuser_protocol =
        flat(diffuser_unet, 32, ValueConfig{transition, 32, 1, true, 32, {1, 2, 4, 8}, 5});
    UNetConfig row_unet = shared_unet;
    row_unet.transition_dim = transition;
    FlatPlanner diffuser_d0 =
        flat(row_unet, 8, ValueConfig{transition, 8, 1, true, 32, {1, 2, 4}, 5});
    FlatPlanner diffuser_x =
        flat(row_unet, 32, ValueConfig{transition, 32, 1, true, 32, {1, 2, 4}, 5});
    const ValueConfig jumpy{kObsDim, 8, 4, false, 32, {1, 2, 4}, 5};
    HierarchicalPlanner hd(scene,
                           untrainedDiffusion(shared_unet, {{0, WindowSpec{8, 4, false}, {{0}}}},
                                              ConditionMode::kStart),
                           untrainedDiffusion(shared_unet, {{0, WindowSpec{8, 1, false}, {{0, 4}}}},
                                              ConditionMode::kStart),
                           untrainedInverseDynamics(), 4, 7, {"ddim", 5, 0.0}, 16,
                           untrainedValue(jumpy), guide);
    UNetConfig hmd_unet = shared_unet;
    hmd_unet.num_levels = 2;
    auto hmd_planner = [&](InferencePath value_gradient) {
      return RecursivePlanner(scene,
                              untrainedDiffusion(hmd_unet,
                                                 {{1, WindowSpec{8, 1, false}, {{0}, {0, 4}}},
                                                  {2, WindowSpec{8, 4, false}, {{0}}}},
                                                 ConditionMode::kStart),
                              std::nullopt, untrainedInverseDynamics(), LevelLayout{{1, 4}, 7, 8},
                              {"ddim", 5, 0.0}, 16, untrainedValue(jumpy, value_gradient), guide);
    };
    RecursivePlanner hmd = hmd_planner(InferencePath::kAuto);
    RecursivePlanner hmd_autograd = hmd_planner(InferencePath::kEager);

    const double reference =
        secondsPerDecision(diffuser_protocol, 64, "ddpm", 20, std::max(1, repeats / 10));
    const double d0 = secondsPerDecision(diffuser_d0, 16, "ddim", 5, repeats);
    const double dx = secondsPerDecision(diffuser_x, 16, "ddim", 5, repeats);
    const double hd_s = secondsPerDecision(hd, 16, "ddim", 5, repeats);
    const double hmd_s = secondsPerDecision(hmd, 16, "ddim", 5, repeats);
    const double hmd_warm = secondsPerDecision(hmd, 16, "ddim", 5, repeats, 0.4);
    const double hmd_autograd_s = secondsPerDecision(hmd_autograd, 16, "ddim", 5, repeats);
    std::printf("hopper return decision (guided, first window of each level), %d thread(s):\n",
                torch::get_num_threads());
    auto row = [](const char* name, double seconds) {
      std::printf("  %-66s %8.4f s  %7.1f Hz\n", name, seconds, 1.0 / seconds);
    };
    row("Diffuser's protocol (H 32, mults 1/2/4/8, 64 candidates, DDPM 20)", reference);
    row("Diffuser (D0) row (H 8, 16 candidates, DDIM 5)", d0);
    row("Diffuser-X row (H 32, 16 candidates, DDIM 5)", dx);
    row("HD-X row (8 x 4 high, 8 low, 16 candidates, DDIM 5)", hd_s);
    row("HM-Diffuser-X row (levels 1/4, 8-state windows, 16 candidates, DDIM 5)", hmd_s);
    row("HM-Diffuser-X row, warm start 0.4 (DDIM 2 of 5)", hmd_warm);
    row("HM-Diffuser-X row, the value's gradient by autograd", hmd_autograd_s);
    std::printf("locomotion_decision_hz: %.1f\n", 1.0 / hmd_s);
    std::printf("locomotion_speedup_vs_diffuser: %.1f\n", reference / hmd_s);
    std::printf("locomotion_decision_hz_warm: %.1f\n", 1.0 / hmd_warm);
    std::printf("locomotion_lean_value_gradient_speedup: %.2f\n", hmd_autograd_s / hmd_s);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_locomotion_bench: %s\n", e.what());
    return 1;
  }
}
