// Progressive Trajectory Extension from the command line:
// `hmd_pte --scene maze2d-large --strategy linear --rounds 5 --base d0.bag --models DIR --out DIR`.
// Resumes a killed run at its first incomplete round; writes per-round bags, statistics and plots.
// `--config config/<scene>-pte.yaml` reads a scene's settings (its bridge geometry); flags given
// beside it override the file. `--normalize-reach` measures delta and the step limit in units of
// D0's spread per reach dimension (full-state scenes: locomotion).
#include <iostream>
#include <memory>

#include "hmd_pte/pte_plots.h"
#include "hmd_pte/pte_run.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/progress.h"
#include "hmd_sim/scene_registry.h"

int main(int argc, char** argv) {
  using namespace hmd_pte;
  try {
    const hmd_sim::CliArgs args(argc, argv,
                                {"scene",
                                 "strategy",
                                 "rounds",
                                 "base",
                                 "models",
                                 "out",
                                 "stitches",
                                 "transitions",
                                 "seed",
                                 "delta",
                                 "candidates",
                                 "max-prefix",
                                 "min-bridge-index",
                                 "max-step",
                                 "sampler",
                                 "steps",
                                 "batch",
                                 "threads",
                                 "max-attempts",
                                 "smooth",
                                 "source-context",
                                 "config"},
                                {"no-plots", "normalize-reach"});
    PteRunSpec spec;
    spec.scene = args.requiredText("scene");
    const auto scene = hmd_sim::makeSceneAdapter(spec.scene);
    spec.base_bag = args.requiredText("base");
    spec.models_dir = args.requiredText("models");
    spec.out_dir = args.requiredText("out");
    PteConfig& c = spec.config;
    if (args.has("config")) c = loadPteConfig(args.requiredText("config"));
    c.strategy = parseStrategy(args.text("strategy", toString(c.strategy)));
    c.rounds = static_cast<int>(args.integer("rounds", c.rounds, 1, 100));
    // A budget flag replaces the file's budget: --stitches alone means a stitch budget.
    const bool transitions_given = args.has("transitions");
    if (args.has("stitches") && !transitions_given) c.transitions = 0;
    c.transitions = args.integer("transitions", c.transitions, 0, 1'000'000'000);
    c.stitches = args.integer("stitches", transitions_given || c.transitions > 0 ? 0 : c.stitches,
                              0, 100'000'000);
    c.seed = args.unsignedInteger("seed", c.seed);
    c.threads = static_cast<int>(args.integer("threads", c.threads, 1, 64));
    c.max_attempts_per_stitch =
        static_cast<int>(args.integer("max-attempts", c.max_attempts_per_stitch, 1, 10000));
    StitchConfig& s = c.stitch;
    s.delta = args.real("delta", s.delta, 1e-6, 100.0);
    s.candidates = static_cast<int>(args.integer("candidates", s.candidates, 0, 100'000'000));
    s.max_prefix = static_cast<int>(args.integer("max-prefix", s.max_prefix, 0, 10000));
    s.min_bridge_index =
        static_cast<int>(args.integer("min-bridge-index", s.min_bridge_index, 1, 10000));
    s.max_step = args.real("max-step", s.max_step, 0.0, 100.0);
    s.normalize_reach = s.normalize_reach || args.isSet("normalize-reach");
    s.sampler = args.text("sampler", s.sampler);
    s.source_context = static_cast<int>(args.integer("source-context", s.source_context, 1, 10000));
    s.smooth_iterations = static_cast<int>(args.integer("smooth", s.smooth_iterations, 0, 10000));
    s.steps = static_cast<int>(args.integer("steps", s.steps, 1, 10000));
    s.batch = static_cast<int>(args.integer("batch", s.batch, 1, 4096));

    std::cout << "PTE " << toString(c.strategy) << " on " << spec.scene << ": " << c.rounds
              << " rounds of "
              << (c.transitions > 0 ? std::to_string(c.transitions) + " transitions"
                                    : std::to_string(c.stitches) + " stitches")
              << ", base " << spec.base_bag << ", models " << spec.models_dir << ", out "
              << spec.out_dir << std::endl;
    std::unique_ptr<hmd_sim::ProgressLine> line;
    PteRunEvents events;
    events.round_started = [&](int round, bool resumed) {
      if (resumed) {
        std::cout << "round " << round << ": complete on disk, loaded" << std::endl;
        return;
      }
      line =
          std::make_unique<hmd_sim::ProgressLine>(std::cout, "round " + std::to_string(round),
                                                  c.transitions > 0 ? c.transitions : c.stitches,
                                                  c.transitions > 0 ? "transitions" : "stitches");
    };
    events.progress = [&](const RoundProgress& p) {
      if (line) line->update(p.budget_is_transitions ? p.transitions : p.accepted);
    };
    events.round_finished = [&](const RoundStats& stats) {
      if (line) {
        line->finish(c.transitions > 0 ? stats.dataset.transitions : stats.dataset.trajectories);
        line.reset();
      }
      std::cout << formatRoundStats(stats) << std::endl;
    };
    const std::vector<RoundStats> rounds = runPte(spec, events);
    std::cout << "\n" << formatRoundStats(rounds.front()) << "\n";
    if (!args.isSet("no-plots")) {
      for (const auto& path : plotRun(spec.out_dir, spec.base_bag, *scene, toString(c.strategy))) {
        std::cout << "wrote " << path << "\n";
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cout << std::endl;  // end a progress line the error interrupted
    std::cerr << "hmd_pte: " << e.what() << "\n";
    return 1;
  }
}
