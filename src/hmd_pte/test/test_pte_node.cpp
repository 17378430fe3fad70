#include <gtest/gtest.h>
#include <hmd_msgs/PteProgress.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>

#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scenes/maze2d/collector.h"

namespace fs = std::filesystem;

namespace {

struct NodeRun {
  int exit_code = -1;
  std::string output;
};

NodeRun runNode(const std::string& arguments) {
  const std::string command = std::string(PTE_NODE_BIN) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  NodeRun run;
  if (pipe == nullptr) return run;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) run.output += buffer;
  run.exit_code = WEXITSTATUS(pclose(pipe));
  return run;
}

class PteNodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("hmd_pte_node_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    hmd_sim::CollectConfig collect;
    collect.scene = "maze2d-large";
    collect.kind = hmd_sim::CollectKind::kBase;
    collect.transitions = 30000;
    hmd_sim::writeDatasetBag((root_ / "d0.bag").string(), hmd_sim::collect(collect));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static std::string arguments(const std::string& name, const std::string& models,
                               const std::string& extra = "") {
    return "__name:=" + name + " _scene:=maze2d-large _base:=" + (root_ / "d0.bag").string() +
           " _models:=" + models + " _out:=" + (root_ / name).string() +
           " _rounds:=2 _stitches:=16 _batch:=32 _threads:=1 _plots:=false " + extra;
  }

  static fs::path root_;
};
fs::path PteNodeTest::root_;

}  // namespace

TEST_F(PteNodeTest, RunsEveryRoundPublishesProgressAndExits) {
  std::mutex mutex;
  hmd_msgs::PteProgress last;
  int messages = 0;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<hmd_msgs::PteProgress>(
      "/pte_run/progress", 100, [&](const hmd_msgs::PteProgress::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        last = *msg;
        ++messages;
      });
  const NodeRun run = runNode(arguments("pte_run", PTE_MODELS_DIR));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (int r = 1; r <= 2; ++r) {
    char name[32];
    std::snprintf(name, sizeof(name), "round-%02d.bag", r);
    const auto trajectories = hmd_sim::readDatasetBag((root_ / "pte_run" / name).string());
    EXPECT_EQ(trajectories.size(), 16U) << name;
  }
  // The last report is latched; wait for it to arrive.
  for (int i = 0; i < 50; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (last.done) break;
    }
    ros::Duration(0.1).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GT(messages, 0);
  EXPECT_TRUE(last.done);
  EXPECT_EQ(last.rounds, 2U);
  EXPECT_EQ(last.message.rfind("done", 0), 0U) << last.message;
}

TEST_F(PteNodeTest, BadParametersExitNamingTheProblem) {
  const NodeRun missing = runNode(arguments("no_models", (root_ / "nowhere").string()));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("nowhere/stitcher"), std::string::npos) << missing.output;

  const NodeRun strategy = runNode(arguments("bad_strategy", PTE_MODELS_DIR, "_strategy:=spiral"));
  EXPECT_EQ(strategy.exit_code, 1);
  EXPECT_NE(strategy.output.find("spiral"), std::string::npos) << strategy.output;

  const NodeRun rounds = runNode(arguments("bad_rounds", PTE_MODELS_DIR, "_rounds:=0"));
  EXPECT_EQ(rounds.exit_code, 1);
  EXPECT_NE(rounds.output.find("~rounds"), std::string::npos) << rounds.output;

  const NodeRun scene = runNode(arguments("bad_scene", PTE_MODELS_DIR, "_scene:=maze2d-moon"));
  EXPECT_EQ(scene.exit_code, 1);
  EXPECT_NE(scene.output.find("maze2d-moon"), std::string::npos) << scene.output;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_pte_node");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
