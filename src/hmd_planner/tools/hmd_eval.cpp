// Scores a planner without ROS: `hmd_eval --planner DIR [--seeds 200] [--task single|multi|return]
// [--out FILE.json] [--png FILE.png] [--threads 2] [--candidates 1] [--sampler ddim] [--steps 20]
// [--eta E] [--controller pd|progress|actions|idm] [--replan-every N --replan-steps K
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
// With --out FILE.json, every finished episode is journaled in FILE.json.episodes until FILE.json
// is written: run again with the same planner files and flags, a killed evaluation resumes at the
// seeds it had not finished (episode_journal.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "hmd_planner/evaluation/episode_journal.h"
#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_planner/planning/model_files.h"
#include "hmd_sim/cli_args.h"
#include "hmd_sim/progress.h"

namespace {

namespace fs = std::filesystem;

// FNV-1a over every file of the planner directory (relative path and bytes, in path order): a
// retrained planner's episodes never resume from the old one's journal.
std::string plannerFilesHash(const std::string& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  uint64_t hash = 14695981039346656037ULL;
  auto mix = [&hash](const char* data, std::streamsize size) {
    for (std::streamsize i = 0; i < size; ++i) {
      hash = (hash ^ static_cast<unsigned char>(data[i])) * 1099511628211ULL;
    }
  };
  std::vector<char> buffer(1 << 16);
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, dir).string();
    mix(name.c_str(), static_cast<std::streamsize>(name.size() + 1));
    std::ifstream in(file, std::ios::binary);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      mix(buffer.data(), in.gcount());
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// Everything an episode's result depends on besides its seed: the planner's files, the flags
// that set the protocol and LibTorch's threads per episode.
std::string journalIdentity(const std::string& planner_dir, const std::string& inference,
                            const hmd_planner::EvalConfig& c) {
  std::ostringstream id;
  id.precision(17);
  id << "planner=" << fs::canonical(planner_dir).string()
     << " files=" << plannerFilesHash(planner_dir) << " inference=" << inference
     << " task=" << c.task << " controller=" << c.controller << " candidates=" << c.candidates
     << " sampler=" << c.sampler << " steps=" << c.steps << " eta=" << c.eta
     << " free_radius=" << c.free_radius << " replan_every=" << c.replan_every
     << " replan_steps=" << c.replan_steps << " replan_lookahead=" << c.replan_lookahead
     << " warm_start_noise=" << c.warm_start_noise
     << " episode_threads=" << hmd_planner::episodeThreads(c);
  return id.str();
}

}  // namespace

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
    std::optional<EpisodeJournal> journal;
    int resumed = 0;  // episodes read back from the journal: the progress line counts the rest
    if (args.has("out")) {
      journal.emplace(
          args.text("out", "") + ".episodes",
          journalIdentity(args.requiredText("planner"), args.text("inference", ""), config));
      if (journal->setAside()) {
        std::printf("%s was written for another planner or protocol: moved to %s.stale\n",
                    journal->path().c_str(), journal->path().c_str());
      }
      // The first episode's states are drawn or written below, and a journal keeps none.
      if (args.has("png") || args.has("trajectory")) journal->forget(config.first_seed);
      for (int i = 0; i < config.seeds; ++i) {
        resumed += static_cast<int>(
            journal->finished().count(config.first_seed + static_cast<uint64_t>(i)));
      }
      if (resumed > 0) {
        std::printf("resuming: %d of %d episodes from %s\n", resumed, config.seeds,
                    journal->path().c_str());
      }
    }
    hmd_sim::ProgressLine line(std::cout, "episodes", config.seeds - resumed, "episodes");
    const EvalSummary summary = evaluate(
        *planner, config, [&](int done) { line.update(done - resumed); },
        journal ? &*journal : nullptr);
    line.finish(config.seeds - resumed);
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
      journal->remove();
      std::printf("wrote %s\n", path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_eval: " << e.what() << "\n";
    return 1;
  }
}
