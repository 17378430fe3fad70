// Scores a planner without ROS: `hmd_eval --planner DIR [--seeds 200] [--task single|multi|return]
// [--out FILE.json] [--png FILE.png] [--threads 2] [--candidates 1] [--sampler ddim] [--steps 20]
// [--eta E] [--controller pd|actions|idm] [--replan-every N --replan-steps K
// [--replan-lookahead S] [--warm-start-noise F]]`. The task defaults to the scene's first (Maze2D
// single, locomotion return). Goal tasks follow the first plan open loop unless --replan-every is
// given (HM-Diffuser keeps its first route and replans to its state S steps ahead); return tasks
// replan every step by default and act through the plan's actions (or --controller idm).
// --warm-start-noise F in (0, 1] warm-starts every replan from the plan being followed, F of the
// schedule run again.
// `--inference auto|eager|lean` overrides the planner.yaml's U-Net forward.
// `--trajectory FILE.csv` writes the first episode's states per step: the executed state and,
// for return tasks, the one the decision before planned for that step (to see whether the
// controller follows the plan, or the plan goes anywhere).
#include <cstdio>
#include <iostream>
#include <optional>

#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_planner/planning/model_files.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/progress.h"

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(
        argc, argv,
        {"planner", "seeds", "task", "out", "threads", "first-seed", "candidates", "sampler",
         "steps", "eta", "free-radius", "png", "replan-every", "replan-steps", "replan-lookahead",
         "inference", "controller", "warm-start-noise", "trajectory"});
    std::optional<InferencePath> inference;
    if (args.has("inference")) {
      inference = parseInferencePath(args.text("inference", ""), "--inference");
    }
    auto planner = loadPlanner(args.requiredText("planner"), inference);
    EvalConfig config;
    config.task = args.text("task", "");
    config.controller = args.text("controller", "");
    config.seeds = static_cast<int>(args.integer("seeds", config.seeds, 1, 100000));
    config.threads = static_cast<int>(args.integer("threads", config.threads, 1, 64));
    config.first_seed = args.unsignedInteger("first-seed", 0);
    config.candidates = static_cast<int>(args.integer("candidates", 0, 0, 256));
    config.sampler = args.text("sampler", "");
    config.steps = static_cast<int>(args.integer("steps", 0, 0, 10000));
    config.eta = args.real("eta", config.eta, -1.0, 1.0);
    config.free_radius = args.real("free-radius", config.free_radius, 0.0, 100.0);
    config.replan_every = static_cast<int>(args.integer("replan-every", -1, 0, 100000));
    config.replan_steps = static_cast<int>(args.integer("replan-steps", 0, 0, 10000));
    config.replan_lookahead =
        static_cast<int>(args.integer("replan-lookahead", config.replan_lookahead, 1, 100000));
    config.warm_start_noise = args.real("warm-start-noise", 0.0, 0.0, 1.0);
    hmd_sim::ProgressLine line(std::cout, "episodes", config.seeds, "episodes");
    const EvalSummary summary = evaluate(*planner, config, [&](int done) { line.update(done); });
    line.finish(config.seeds);
    const EvalConfig& protocol = summary.protocol;
    if (planner->scene().hasGoal()) {
      std::printf(
          "| scene | planner | task | seeds | score (mean ± s.e.) | success | plan time |\n");
      std::printf("| %s | %s | %s | %zu | %.1f ± %.1f | %.0f%% | %.3f s |\n", summary.scene.c_str(),
                  summary.planner.c_str(), summary.task.c_str(), summary.episodes.size(),
                  summary.mean, summary.stderr_, 100.0 * summary.success_rate,
                  summary.mean_plan_seconds);
    } else {
      std::printf(
          "| scene | planner | task | controller | seeds | score (mean ± s.e.) | "
          "survived | mean steps |\n");
      std::printf("| %s | %s | %s | %s | %zu | %.1f ± %.1f | %.0f%% | %.0f |\n",
                  summary.scene.c_str(), summary.planner.c_str(), summary.task.c_str(),
                  protocol.controller.c_str(), summary.episodes.size(), summary.mean,
                  summary.stderr_, 100.0 * summary.survival_rate, summary.mean_steps);
    }
    if (protocol.replan_every > 0) {
      std::printf("replanning every %d steps: %.4f s per decision (%.1f Hz)\n",
                  protocol.replan_every, summary.mean_replan_seconds,
                  summary.mean_replan_seconds > 0 ? 1.0 / summary.mean_replan_seconds : 0.0);
    }
    std::printf("normalized score: %.1f\n", summary.mean);
    if (args.has("png")) {
      const EpisodeResult& first = summary.episodes.front();
      char title[200];
      if (planner->scene().hasGoal()) {
        std::snprintf(title, sizeof(title),
                      "%s %s seed %llu: score %.1f, levels %d..1, grey = executed",
                      summary.planner.c_str(), summary.scene.c_str(),
                      static_cast<unsigned long long>(first.seed), first.score, first.start_level);
      } else {
        std::snprintf(title, sizeof(title),
                      "%s %s seed %llu: score %.1f over %d steps; marked = planned one step ahead",
                      summary.planner.c_str(), summary.scene.c_str(),
                      static_cast<unsigned long long>(first.seed), first.score, first.steps);
      }
      plotEpisode(planner->scene(), first, title, args.text("png", ""));
      std::printf("wrote %s\n", args.text("png", "").c_str());
    }
    if (args.has("trajectory")) {
      const std::string path = args.text("trajectory", "");
      writeTextAtomically(path, toTrajectoryCsv(summary.episodes.front()));
      std::printf("wrote %s\n", path.c_str());
    }
    if (args.has("out")) {
      const std::string path = args.text("out", "");
      writeTextAtomically(path, toJson(summary));
      std::printf("wrote %s\n", path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_eval: " << e.what() << "\n";
    return 1;
  }
}
