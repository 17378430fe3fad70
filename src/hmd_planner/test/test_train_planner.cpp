#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hmd_planner/planning/planner.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;

namespace {

// `make train SCENE= PLANNER= DATA= OUT=` end to end: scripts/train-planner on a small U-Maze set
// with every step count scaled down, so the check is the plumbing (recipes, resume, the
// planner.yaml it writes), not plan quality.
class TrainPlannerScript : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("hmd_train_planner_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    hmd_sim::writeDatasetBag(
        (root_ / "umaze.bag").string(),
        hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(50000, 0, 2));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // Runs the script with its output in `log`; returns the exit status.
  static int trainPlanner(const std::string& planner, const std::string& data, const fs::path& out,
                          std::string* log) {
    const fs::path script =
        fs::canonical(HMD_SOURCE_DIR).parent_path().parent_path() / "scripts" / "train-planner";
    const fs::path log_file = out.string() + ".log";
    const std::string command = "STEP_SCALE=0.0002 THREADS=1 bash " + script.string() +
                                " maze2d-umaze " + planner + " " + data + " " + out.string() +
                                " > " + log_file.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log_file);
    std::stringstream text;
    text << in.rdbuf();
    *log = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  static fs::path root_;
};
fs::path TrainPlannerScript::root_;

}  // namespace

TEST_F(TrainPlannerScript, TrainsEveryNetworkOfAnHmdPlannerAndWritesOneThatPlans) {
  const fs::path out = root_ / "hmd";
  std::string log;
  ASSERT_EQ(trainPlanner("hmd", (root_ / "umaze.bag").string(), out, &log), 0) << log;
  for (const char* net : {"diffusion", "depth", "inverse_dynamics"}) {
    EXPECT_TRUE(fs::exists(out / net / "weights.pt")) << net;
    EXPECT_TRUE(fs::exists(out / "recipes" / (std::string(net) + ".yaml"))) << net;
  }
  EXPECT_TRUE(fs::exists(out / "diffusion" / "plan_validity.csv"));
  auto planner = hmd_planner::loadPlanner(out.string());
  EXPECT_EQ(planner->kind(), "hmd");
  hmd_planner::PlanRequest request;
  request.start = Eigen::Vector4d(3.0, 1.0, 0.0, 0.0);
  request.goal = Eigen::Vector2d(1.0, 1.0);
  const hmd_planner::PlanResult plan = planner->plan(request);
  EXPECT_GT(plan.dense.rows(), 1);
  // A rerun resumes every network from its finished checkpoint instead of starting over.
  ASSERT_EQ(trainPlanner("hmd", (root_ / "umaze.bag").string(), out, &log), 0) << log;
  EXPECT_EQ(log.find("already holds a checkpoint"), std::string::npos) << log;
}

TEST_F(TrainPlannerScript, BadArgumentsNameWhatIsWrong) {
  std::string log;
  EXPECT_EQ(trainPlanner("flat", (root_ / "umaze.bag").string(), root_ / "flat", &log), 2);
  EXPECT_NE(log.find("PLANNER 'flat' is unknown: expected diffuser, hd or hmd"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(root_ / "flat"));
  EXPECT_EQ(trainPlanner("hd", (root_ / "missing.bag").string(), root_ / "hd", &log), 2);
  EXPECT_NE(log.find("DATA: '" + (root_ / "missing.bag").string() + "' is not a file"),
            std::string::npos)
      << log;
}
