#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "hmd_planner/planning/planner.h"

namespace fs = std::filesystem;

namespace {

// `make reproduce SCENE=maze2d-large` end to end at a tiny scale (20k D0 transitions, three PTE
// rounds of 15k with the committed stitcher, every step count x 0.0005, 2 seeds): the check is
// the staging — every stage leaves its record and float16 model, a rerun runs nothing, and a
// machine without the local checkpoints goes on from the committed weights.
class ReproduceScript : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("hmd_reproduce_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "docs");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // Runs scripts/reproduce with the tiny-scale knobs, then `env` (which overrides them); returns
  // the exit status and the output in `log`.
  static int reproduce(const std::string& env, const std::string& args, std::string* log) {
    const fs::path script =
        fs::canonical(HMD_SOURCE_DIR).parent_path().parent_path() / "scripts" / "reproduce";
    const fs::path log_file = root_ / "reproduce.log";
    const std::string command =
        "WORK=" + (root_ / "work").string() + " MODELS=" + (root_ / "models").string() +
        " DOCS=" + (root_ / "docs").string() +
        " D0_TRANSITIONS=20000 PTE_TRANSITIONS=15000 ROUNDS=3 STEP_SCALE=0.0005 SEEDS=2"
        " THREADS=1 " +
        env + " bash " + script.string() + " " + args + " > " + log_file.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log_file);
    std::stringstream text;
    text << in.rdbuf();
    *log = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  static YAML::Node config(const std::string& row, const std::string& net) {
    return YAML::LoadFile((root_ / "models" / row / net / "config.yaml").string());
  }

  static fs::path root_;
};
fs::path ReproduceScript::root_;

const char* const kStages[] = {"diffuser-diffusion-1",
                               "diffuser-diffusion-2",
                               "diffuser-heads",
                               "diffuser-eval",
                               "diffuser-x-diffusion-1",
                               "diffuser-x-diffusion-2",
                               "diffuser-x-heads",
                               "diffuser-x-eval",
                               "hd-x-high-1",
                               "hd-x-low-1",
                               "hd-x-heads",
                               "hd-x-eval",
                               "hmd-x-diffusion-1",
                               "hmd-x-diffusion-2",
                               "hmd-x-heads",
                               "hmd-x-eval"};

}  // namespace

TEST_F(ReproduceScript, RunsEveryStageAndGoesOnFromTheCommittedModelsOnAFreshMachine) {
  std::string log;
  // One machine runs HM-Diffuser-X's first stage and is gone; the next has only the repository.
  ASSERT_EQ(reproduce("ROW=hmd-x STAGES=1", "maze2d-large", &log), 0) << log;
  EXPECT_NE(log.find("1 stage(s) run"), std::string::npos) << log;
  const auto first_stage_steps =
      YAML::LoadFile((root_ / "models" / "stages" / "hmd-x-diffusion-1.yaml").string())["steps"]
          .as<int64_t>();
  fs::remove_all(root_ / "work");
  ASSERT_EQ(reproduce("", "maze2d-large", &log), 0) << log;
  EXPECT_NE(log.find("with a fresh optimiser"), std::string::npos) << log;
  for (const char* stage : kStages) {
    EXPECT_TRUE(fs::exists(root_ / "models" / "stages" / (std::string(stage) + ".yaml")))
        << stage << "\n"
        << log;
  }
  const YAML::Node provenance = config("hmd-x", "diffusion")["provenance"];
  EXPECT_EQ(provenance["restarted_from_weights_at"].as<std::vector<int64_t>>(),
            std::vector<int64_t>{first_stage_steps});
  EXPECT_EQ(config("hmd-x", "diffusion")["weights_dtype"].as<std::string>(), "fp16");
  EXPECT_GT(config("hmd-x", "diffusion")["parameters"].as<int64_t>(), 100000);
  EXPECT_EQ(config("hd-x", "high")["weights_dtype"].as<std::string>(), "fp16");
  EXPECT_FALSE(fs::exists(root_ / "models" / "hmd-x" / "diffusion" / "checkpoint"));
  for (const char* row : {"diffuser", "diffuser-x", "hd-x", "hmd-x"}) {
    auto planner = hmd_planner::loadPlanner((root_ / "models" / row).string());
    hmd_planner::PlanRequest request;
    request.start = Eigen::Vector4d(1.0, 1.0, 0.0, 0.0);
    request.goal = Eigen::Vector2d(7.0, 10.0);
    EXPECT_GT(planner->plan(request).dense.rows(), 1) << row;
    EXPECT_TRUE(fs::exists(root_ / "work" / ("eval-" + std::string(row) + "-single-2.json")));
  }
  // HD-X and HM-Diffuser-X train the same inverse-dynamics recipe on the same rounds: one thread
  // gives the same weights, kept once (the later row links to the earlier one's).
  const fs::path hd_idm = root_ / "models" / "hd-x" / "inverse_dynamics";
  const fs::path hmd_idm = root_ / "models" / "hmd-x" / "inverse_dynamics";
  EXPECT_NE(fs::is_symlink(hd_idm), fs::is_symlink(hmd_idm)) << log;
  EXPECT_EQ(fs::canonical(hd_idm), fs::canonical(hmd_idm));
  // Large's HM-Diffuser-X spans 38 x 15 = 570 steps, past its longest expert path (520).
  EXPECT_EQ(hmd_planner::loadPlanner((root_ / "models" / "hmd-x").string())->levels(), 3);

  ASSERT_EQ(reproduce("", "maze2d-large status", &log), 0) << log;
  EXPECT_NE(log.find("budget left: 0 core-hours"), std::string::npos) << log;
  ASSERT_EQ(reproduce("", "maze2d-large", &log), 0) << log;
  EXPECT_NE(log.find("0 stage(s) run"), std::string::npos) << log;
}

// `make reproduce SCENE=maze2d-large KIND=standard` at the same tiny scale: the standard-data
// table trains Diffuser, HD and HM-Diffuser on the standard dataset alone (no PTE stage), at the
// extendable table's geometry, and each row's planner plans the simulator's scene.
TEST_F(ReproduceScript, StandardTableTrainsEveryPlannerOnTheStandardDataset) {
  std::string log;
  const fs::path work = root_ / "standard-work";
  const fs::path models = root_ / "standard-models";
  ASSERT_EQ(reproduce("WORK=" + work.string() + " MODELS=" + models.string(),
                      "maze2d-large-standard", &log),
            0)
      << log;
  EXPECT_NE(log.find("collecting standard data on maze2d-large"), std::string::npos) << log;
  EXPECT_EQ(log.find("stage pte"), std::string::npos) << log;
  for (const char* stage : {"diffuser-diffusion-3", "diffuser-eval", "hd-high-2", "hd-low-1",
                            "hd-heads", "hd-eval", "hmd-diffusion-3", "hmd-heads", "hmd-eval"}) {
    EXPECT_TRUE(fs::exists(models / "stages" / (std::string(stage) + ".yaml"))) << stage << "\n"
                                                                                << log;
  }
  const std::map<std::string, std::string> first_network = {
      {"diffuser", "diffusion"}, {"hd", "high"}, {"hmd", "diffusion"}};
  for (const auto& [row, net] : first_network) {
    const YAML::Node config = YAML::LoadFile((models / row / net / "config.yaml").string());
    EXPECT_EQ(config["provenance"]["datasets"][0].as<std::string>(), (work / "d0.bag").string())
        << row;
    EXPECT_EQ(YAML::LoadFile((models / row / "planner.yaml").string())["scene"].as<std::string>(),
              "maze2d-large")
        << row;
    auto planner = hmd_planner::loadPlanner((models / row).string());
    hmd_planner::PlanRequest request;
    request.start = Eigen::Vector4d(1.0, 1.0, 0.0, 0.0);
    request.goal = Eigen::Vector2d(7.0, 10.0);
    EXPECT_GT(planner->plan(request).dense.rows(), 1) << row;
    EXPECT_TRUE(fs::exists(work / ("eval-" + row + "-multi-2.json"))) << row;
  }
  // The extendable table's geometry: HM-Diffuser's three levels span 38 x 15 = 570 steps and
  // Diffuser plans 528 states.
  EXPECT_EQ(hmd_planner::loadPlanner((models / "hmd").string())->levels(), 3);
  // Large's protocol: HM-Diffuser learned its goal pinned at 26, 32 or 38 intervals and plans 4
  // candidates at each span, the others 12; the paper's one plan per request is scored beside.
  const YAML::Node hmd = YAML::LoadFile((models / "hmd/diffusion/config.yaml").string());
  EXPECT_EQ(hmd["network"]["levels"][2]["conditions"].as<std::vector<std::vector<int>>>(),
            (std::vector<std::vector<int>>{{0, 26}, {0, 32}, {0, 38}}));
  EXPECT_EQ(hmd["network"]["levels"][0]["conditions"].size(), 6u);
  const YAML::Node hmd_planner_yaml = YAML::LoadFile((models / "hmd/planner.yaml").string());
  EXPECT_EQ(hmd_planner_yaml["goal_intervals"].as<std::vector<int>>(),
            (std::vector<int>{26, 32, 38}));
  EXPECT_EQ(hmd_planner_yaml["candidates"].as<int>(), 4);
  // A plan through a wall from the depth head's level is planned again one level up.
  ASSERT_TRUE(hmd_planner_yaml["escalate_infeasible"]);
  EXPECT_TRUE(hmd_planner_yaml["escalate_infeasible"].as<bool>());
  EXPECT_EQ(YAML::LoadFile((models / "hd/planner.yaml").string())["candidates"].as<int>(), 12);
  for (const char* json : {"eval-hd-single-2.json", "eval-hd-single-paper-2.json"}) {
    const YAML::Node eval = YAML::LoadFile((work / json).string());
    EXPECT_EQ(eval["protocol"]["candidates"].as<int>(),
              std::string(json).find("paper") == std::string::npos ? 12 : 1)
        << json;
  }
  const YAML::Node diffuser = YAML::LoadFile((models / "diffuser/diffusion/config.yaml").string());
  EXPECT_EQ(diffuser["network"]["levels"][0]["window"]["horizon"].as<int>(), 528);
  ASSERT_EQ(reproduce("WORK=" + work.string() + " MODELS=" + models.string(),
                      "maze2d-large-standard status", &log),
            0)
      << log;
  EXPECT_NE(log.find("budget left: 0 core-hours"), std::string::npos) << log;
}

// `make reproduce SCENE=hopper KIND=medium` at a tiny scale: 20k transitions of the committed
// medium actor cut into 10-step segments, two Exponential PTE rounds of 15k with the committed
// hopper-medium stitcher, every step count x 0.0005, 2 seeds (1 of Diffuser's own protocol, its
// batch cut to 4).
// Every row's stages leave their records and float16 models, and every row's planner plans for
// return from a real hopper start.
TEST_F(ReproduceScript, RunsEveryLocomotionStageAndEveryRowPlansForReturn) {
  std::string log;
  ASSERT_EQ(reproduce("ROUNDS=2 FULL_PROTOCOL_SEEDS=1 FULL_PROTOCOL_CANDIDATES=4 WORK=" +
                          (root_ / "hopper-work").string() +
                          " MODELS=" + (root_ / "hopper-models").string(),
                      "hopper-medium", &log),
            0)
      << log;
  const char* const stages[] = {"diffuser-diffusion-1",
                                "diffuser-value-1",
                                "diffuser-heads",
                                "diffuser-eval",
                                "diffuser-x-diffusion-1",
                                "diffuser-x-value-1",
                                "diffuser-x-heads",
                                "diffuser-x-eval",
                                "hd-x-high-1",
                                "hd-x-low-1",
                                "hd-x-value-1",
                                "hd-x-heads",
                                "hd-x-eval",
                                "hmd-x-diffusion-1",
                                "hmd-x-value-1",
                                "hmd-x-heads",
                                "hmd-x-eval"};
  const fs::path models = root_ / "hopper-models";
  for (const char* stage : stages) {
    EXPECT_TRUE(fs::exists(models / "stages" / (std::string(stage) + ".yaml"))) << stage << "\n"
                                                                                << log;
  }
  // The committed stitcher is used, not retrained.
  EXPECT_FALSE(fs::exists(models / "stages" / "pte-stitcher-1.yaml"));
  EXPECT_TRUE(fs::exists(root_ / "hopper-work" / "pte-exponential" / "round-02.bag"));
  // D0's value sums to its segment's end; the -X rows' the span of their windows (a stitched
  // trajectory's end says nothing about the state).
  const std::map<std::string, int> return_horizons = {
      {"diffuser", 0}, {"diffuser-x", 32}, {"hd-x", 29}, {"hmd-x", 29}};
  for (const char* row : {"diffuser", "diffuser-x", "hd-x", "hmd-x"}) {
    const YAML::Node value = YAML::LoadFile((models / row / "value" / "config.yaml").string());
    EXPECT_EQ(value["weights_dtype"].as<std::string>(), "fp16") << row;
    EXPECT_EQ(value["network"]["return_horizon"].as<int>(), return_horizons.at(row)) << row;
    auto planner = hmd_planner::loadPlanner((models / row).string());
    EXPECT_TRUE(planner->maximisesReturn()) << row;
    hmd_planner::PlanRequest request;
    request.objective = "return";
    request.start = Eigen::VectorXd::Zero(11);
    request.start(0) = 1.25;  // the torso height a hopper resets to
    const hmd_planner::PlanResult plan = planner->plan(request);
    EXPECT_GT(plan.dense.rows(), 1) << row;
    EXPECT_EQ(plan.candidate_value.size(), 16U) << row;
    EXPECT_TRUE(fs::exists(root_ / "hopper-work" / ("eval-" + std::string(row) + "-return-2.json")))
        << row;
  }
  EXPECT_TRUE(fs::exists(root_ / "hopper-work" / "eval-diffuser-return-full-1.json"));
  // HM-Diffuser-X's dense level learns from D0's segments, its jumpy level from the rounds, and
  // both plan actions: it acts on them, with no inverse-dynamics head.
  const YAML::Node hmd = YAML::LoadFile((models / "hmd-x" / "diffusion" / "config.yaml").string());
  const YAML::Node hmd_levels = hmd["network"]["levels"];
  ASSERT_EQ(hmd_levels.size(), 2U);
  ASSERT_TRUE(hmd_levels[0]["datasets"]) << "the dense level has no datasets of its own";
  EXPECT_EQ(hmd_levels[0]["datasets"][0].as<std::string>(),
            (root_ / "hopper-work" / "d0.bag").string());
  EXPECT_FALSE(hmd_levels[1]["datasets"]);
  for (const YAML::Node& level : hmd_levels) {
    EXPECT_TRUE(level["window"]["include_actions"].as<bool>());
  }
  EXPECT_FALSE(fs::exists(models / "hmd-x" / "inverse_dynamics"));
  EXPECT_FALSE(YAML::LoadFile((models / "hmd-x" / "planner.yaml").string())["inverse_dynamics"]);
  // Diffuser plans the 8 states a segment holds, Diffuser-X Diffuser's 32.
  const YAML::Node flat_x =
      YAML::LoadFile((models / "diffuser-x" / "diffusion" / "config.yaml").string());
  EXPECT_EQ(flat_x["network"]["levels"][0]["window"]["horizon"].as<int>(), 32);
  ASSERT_EQ(reproduce("WORK=" + (root_ / "hopper-work").string() +
                          " MODELS=" + (root_ / "hopper-models").string(),
                      "hopper-medium status", &log),
            0)
      << log;
  EXPECT_NE(log.find("budget left: 0 core-hours"), std::string::npos) << log;
  // Killed during Diffuser's own protocol, the eval stage keeps the lighter evaluation it had
  // finished and runs only the other.
  fs::remove(models / "stages" / "diffuser-eval.yaml");
  fs::remove(root_ / "hopper-work" / "eval-diffuser-return-full-1.json");
  ASSERT_EQ(
      reproduce("ROUNDS=2 FULL_PROTOCOL_SEEDS=1 FULL_PROTOCOL_CANDIDATES=4 ROW=diffuser WORK=" +
                    (root_ / "hopper-work").string() +
                    " MODELS=" + (root_ / "hopper-models").string(),
                "hopper-medium", &log),
      0)
      << log;
  EXPECT_NE(log.find("eval-diffuser-return-2.json: kept"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(root_ / "hopper-work" / "eval-diffuser-return-full-1.json")) << log;
  EXPECT_TRUE(fs::exists(models / "stages" / "diffuser-eval.yaml")) << log;
  // A scored row whose weights leave the tree: the page, rewritten from what is committed, says
  // so and how to get them back; a linked head says whose weights it shares.
  fs::copy_file(root_ / "hopper-work" / "eval-diffuser-x-return-2.json",
                root_ / "docs" / "eval-hopper-medium-extendable-diffuser-x-return-2.json",
                fs::copy_options::overwrite_existing);
  fs::remove_all(models / "diffuser-x");
  // A head kept once for two rows, as pack_network keeps Kitchen's identical value heads.
  fs::remove_all(models / "hd-x" / "value");
  fs::create_directory_symlink("../hmd-x/value", models / "hd-x" / "value");
  ASSERT_EQ(reproduce("ROUNDS=2 WORK=" + (root_ / "hopper-work").string() +
                          " MODELS=" + (root_ / "hopper-models").string(),
                      "hopper-medium table", &log),
            0)
      << log;
  std::ifstream page(root_ / "docs" / "pte-table-hopper-medium.md");
  std::stringstream page_text;
  page_text << page.rdbuf();
  EXPECT_NE(page_text.str().find("(weights not kept in the tree"), std::string::npos)
      << page_text.str();
  EXPECT_NE(page_text.str().find("the same weights as hmd-x's"), std::string::npos)
      << page_text.str();
  EXPECT_NE(page_text.str().find("| HM-Diffuser-X | dense level D0 segments, jumpy level PTE "
                                 "rounds 1-2 | levels j = (1, 4), 8 states + actions |"),
            std::string::npos)
      << page_text.str();
}

// At full scale a committing run puts the table page into each stage's commit, written from what
// that commit holds. A repository of its own holds a copy of Large's committed HM-Diffuser-X with
// every stage but its evaluation done (the one stage cheap at full scale, 2 seeds), and an interim
// record that a lane beside it has not committed.
TEST_F(ReproduceScript, ACommittingRunCommitsTheTablePageAsItsCommitHoldsIt) {
  const fs::path source = fs::canonical(HMD_SOURCE_DIR).parent_path().parent_path();
  const fs::path committed = source / "src/hmd_planner/models/extendable/maze2d-large";
  const fs::path repo = root_ / "repo";
  const fs::path models = repo / "models";
  fs::create_directories(repo / "docs");
  fs::create_directories(models / "stages");
  fs::create_directory_symlink(source / "scripts", repo / "scripts");
  fs::create_directory_symlink(source / "catkin_ws", repo / "catkin_ws");
  fs::copy(committed / "hmd-x", models / "hmd-x", fs::copy_options::recursive);
  for (const char* stage :
       {"hmd-x-diffusion-1", "hmd-x-diffusion-2", "hmd-x-diffusion-3", "hmd-x-heads"}) {
    fs::copy_file(committed / "stages" / (std::string(stage) + ".yaml"),
                  models / "stages" / (std::string(stage) + ".yaml"));
  }
  const std::string git = "git -C " + repo.string() + " ";
  ASSERT_EQ(std::system((git + "init -q && " + git + "config user.name test && " + git +
                         "config user.email test@example.invalid && " + git + "add models && " +
                         git + "commit -qm models")
                            .c_str()),
            0);
  std::ofstream(models / "stages" / "hd-x-high-1.yaml")
      << "stage: hd-x-high-1\nartifact: models/hd-x/high\nseconds: 1\nthreads: 1\n"
         "finished: 2026-01-01T00:00:00Z\nsteps: 100\n";
  std::string log;
  ASSERT_EQ(
      reproduce("HMD_ROOT=" + repo.string() + " WORK=" + (root_ / "repo-work").string() +
                    " MODELS=" + models.string() + " DOCS=" + (repo / "docs").string() +
                    " PTE_MODELS=" + (source / "src/hmd_pte/models/maze2d-large-pte").string() +
                    " D0_TRANSITIONS=1000000 PTE_TRANSITIONS=1000000 ROUNDS=5 STEP_SCALE=1"
                    " ROW=hmd-x COMMIT=1",
                "maze2d-large", &log),
      0)
      << log;
  const auto output = [](const std::string& command) {
    std::string text;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    while (pipe != nullptr && std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
    if (pipe != nullptr) ::pclose(pipe);
    return text;
  };
  const std::string files = output(git + "show --name-only --format= HEAD");
  for (const char* file : {"docs/pte-table-maze2d-large.md", "models/stages/hmd-x-eval.yaml",
                           "docs/eval-maze2d-large-extendable-hmd-x-single-2.json"}) {
    EXPECT_NE(files.find(file), std::string::npos) << file << "\n" << files << log;
  }
  const std::string page = output(git + "show HEAD:docs/pte-table-maze2d-large.md");
  EXPECT_NE(page.find("| hmd-x-eval | docs/eval-maze2d-large-extendable-hmd-x-single-2.json"),
            std::string::npos)
      << page;
  EXPECT_EQ(page.find("hd-x-high-1"), std::string::npos) << page;
  // The working tree's page shows this machine's progress, the uncommitted lane's included.
  std::ifstream working(repo / "docs" / "pte-table-maze2d-large.md");
  std::stringstream working_text;
  working_text << working.rdbuf();
  EXPECT_NE(working_text.str().find("| hd-x-high-1 |"), std::string::npos) << working_text.str();
}

TEST_F(ReproduceScript, BadArgumentsNameWhatIsWrong) {
  std::string log;
  EXPECT_EQ(reproduce("", "maze2d-umaze", &log), 2);
  EXPECT_NE(log.find("expected maze2d-large, maze2d-giant or maze2d-xxlarge"), std::string::npos)
      << log;
  EXPECT_EQ(reproduce("ROW=flat", "maze2d-large", &log), 2);
  EXPECT_NE(log.find("ROW is 'flat'"), std::string::npos) << log;
  EXPECT_EQ(reproduce("ROW=hd-x", "maze2d-large-standard status", &log), 2);
  EXPECT_NE(log.find("ROW is 'hd-x': expected one of diffuser hd hmd or data"), std::string::npos)
      << log;
  EXPECT_EQ(reproduce("", "maze2d-large statuss", &log), 2);
  EXPECT_NE(log.find("expected status"), std::string::npos) << log;
  EXPECT_EQ(reproduce("BUDGET_CORE_HOURS=two", "maze2d-large status", &log), 2);
  EXPECT_NE(log.find("BUDGET_CORE_HOURS is 'two'"), std::string::npos) << log;
  EXPECT_EQ(reproduce("", "hopper-expert status", &log), 2);
  EXPECT_NE(log.find("expected hopper-<kind> or walker2d-<kind> with kind medium-replay, medium or "
                     "medium-expert"),
            std::string::npos)
      << log;
}
