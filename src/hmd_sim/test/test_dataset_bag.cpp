#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scenes/maze2d/collector.h"

namespace fs = std::filesystem;

namespace {

class DatasetBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmd_bag_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<hmd_sim::TrajectoryRecord> sample(uint64_t seed) {
    return hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(5000, seed, 2);
  }

  fs::path dir_;
};

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_F(DatasetBagTest, RoundTripIsExact) {
  auto records = sample(3);
  records.front().source = hmd_sim::TrajectorySource::kPte;
  records.front().round = 2;
  records.front().parent_ids = {4, 9};
  const fs::path path = dir_ / "d.bag";
  hmd_sim::writeDatasetBag(path.string(), records);
  EXPECT_TRUE(hmd_sim::readDatasetBag(path.string()) == records);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path(), path) << "temporary file left behind";
  }
}

TEST_F(DatasetBagTest, SameSeedGivesTheSameBytes) {
  hmd_sim::writeDatasetBag((dir_ / "a.bag").string(), sample(5));
  hmd_sim::writeDatasetBag((dir_ / "b.bag").string(), sample(5));
  EXPECT_EQ(readBytes(dir_ / "a.bag"), readBytes(dir_ / "b.bag"));
}

TEST_F(DatasetBagTest, TruncatedBagNamesTheFile) {
  const fs::path path = dir_ / "cut.bag";
  hmd_sim::writeDatasetBag(path.string(), sample(1));
  fs::resize_file(path, fs::file_size(path) / 2);
  try {
    hmd_sim::readDatasetBag(path.string());
    FAIL() << "a truncated bag was read";
  } catch (const hmd_sim::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(DatasetBagTest, MissingAndForeignFilesNameTheFile) {
  const fs::path missing = dir_ / "missing.bag";
  EXPECT_THROW(hmd_sim::readDatasetBag(missing.string()), hmd_sim::DatasetError);
  const fs::path text = dir_ / "text.bag";
  std::ofstream(text) << "not a bag";
  try {
    hmd_sim::readDatasetBag(text.string());
    FAIL();
  } catch (const hmd_sim::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find(text.string()), std::string::npos) << e.what();
  }
}

TEST_F(DatasetBagTest, InconsistentRecordIsNotWritten) {
  auto records = sample(2);
  records[1].actions.pop_back();
  const fs::path path = dir_ / "bad.bag";
  EXPECT_THROW(hmd_sim::writeDatasetBag(path.string(), records), hmd_sim::DatasetError);
  EXPECT_FALSE(fs::exists(path));
}

// Bags written before hmd_msgs/Trajectory gained terminal flags and states hold messages of the
// old definition, which hmd_msgs/TrajectoryV1 keeps field for field (the MD5 sum of the old
// definition, as `rosbag info` shows it on such a bag). The reader still accepts them.
TEST_F(DatasetBagTest, BagsOfTheOldDefinitionStayReadable) {
  ASSERT_EQ(std::string(ros::message_traits::MD5Sum<hmd_msgs::TrajectoryV1>::value()),
            "41a014410d85b9d1d89207b8c6562544");
  hmd_sim::CollectConfig config;
  config.scene = "maze2d-umaze";
  config.kind = hmd_sim::CollectKind::kBase;
  config.transitions = 400;
  config.seed = 5;
  const auto fresh = hmd_sim::collect(config);
  const std::string old_bag = (dir_ / "old.bag").string();
  {
    ros::Time::init();
    rosbag::Bag bag(old_bag, rosbag::bagmode::Write);
    for (size_t i = 0; i < fresh.size(); ++i) {
      const hmd_msgs::Trajectory current = hmd_sim::toMessage(fresh[i]);
      hmd_msgs::TrajectoryV1 old;
      old.scene = current.scene;
      old.id = current.id;
      old.length = current.length;
      old.obs_dim = current.obs_dim;
      old.action_dim = current.action_dim;
      old.observations = current.observations;
      old.actions = current.actions;
      old.rewards = current.rewards;
      old.goal = current.goal;
      old.source = current.source;
      old.round = current.round;
      old.parent_ids = current.parent_ids;
      old.seed = current.seed;
      bag.write(hmd_sim::kTrajectoryTopic, ros::Time(1 + static_cast<double>(i)), old);
    }
  }
  const auto records = hmd_sim::readDatasetBag(old_bag);
  ASSERT_EQ(records.size(), fresh.size());
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_FALSE(records[i].terminated);
    EXPECT_FALSE(records[i].truncated);
    EXPECT_EQ(records[i].state_dim, 0);
    EXPECT_TRUE(records[i] == fresh[i]) << "trajectory " << i;
  }
  // Rewritten, it becomes a bag of the current definition with the same content.
  const fs::path path = dir_ / "migrated.bag";
  hmd_sim::writeDatasetBag(path.string(), records);
  EXPECT_TRUE(hmd_sim::readDatasetBag(path.string()) == records);
}

TEST_F(DatasetBagTest, EpisodeFieldsRoundTrip) {
  hmd_sim::TrajectoryRecord record;
  record.scene = "hopper";
  record.id = 7;
  record.obs_dim = 2;
  record.action_dim = 1;
  record.observations = {0.1F, 0.2F, 0.3F, 0.4F};
  record.actions = {0.5F, -0.5F};
  record.rewards = {1.0F, 2.0F};
  record.source = hmd_sim::TrajectorySource::kSegment;
  record.terminated = true;
  record.state_dim = 3;
  record.states = {1, 2, 3, 4, 5, 6};
  record.episode_id = 3;
  record.episode_offset = 20;
  const fs::path path = dir_ / "episode.bag";
  hmd_sim::writeDatasetBag(path.string(), {record});
  const auto back = hmd_sim::readDatasetBag(path.string());
  ASSERT_EQ(back.size(), 1U);
  EXPECT_TRUE(back[0] == record);

  record.truncated = true;  // exclusive with terminated
  EXPECT_THROW(hmd_sim::writeDatasetBag((dir_ / "bad.bag").string(), {record}),
               hmd_sim::DatasetError);
  record.truncated = false;
  record.states.pop_back();
  EXPECT_THROW(hmd_sim::writeDatasetBag((dir_ / "bad.bag").string(), {record}),
               hmd_sim::DatasetError);
}

// scripts/dataset-steps on a reference bag and a copy whose trajectories jump half-way: the copy's
// steps above the reference's 99.9th percentile show up (one per trajectory), the reference's own
// share stays at about 0.1%, and dimensions outside the observation are refused by name.
TEST_F(DatasetBagTest, DatasetStepsScriptFindsStepsFasterThanTheReference) {
  auto records = sample(4);
  hmd_sim::writeDatasetBag((dir_ / "reference.bag").string(), records);
  int steps = 0;
  int jumps = 0;
  for (auto& record : records) {
    const int half = record.length() / 2;
    if (half > 0) ++jumps;
    for (int t = half; t < record.length(); ++t) {  // x moves 3 at once, then stays moved
      record.observations[static_cast<size_t>(t) * static_cast<size_t>(record.obs_dim)] += 3.0F;
    }
    steps += record.length() - 1;
  }
  hmd_sim::writeDatasetBag((dir_ / "jumps.bag").string(), records);
  const fs::path script =
      fs::canonical(HMD_SOURCE_DIR).parent_path().parent_path() / "scripts" / "dataset-steps";
  auto run = [&](const std::string& args, std::string* output) {
    const fs::path out = dir_ / "steps.txt";
    const std::string command = script.string() + " " + args + " > " + out.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(out);
    *output = {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string text;
  ASSERT_EQ(
      run((dir_ / "reference.bag").string() + " " + (dir_ / "jumps.bag").string() + " --dims 0,1",
          &text),
      0)
      << text;
  // The share column of each bag's row: the text after the row's 5th '|'.
  auto share = [&](const std::string& bag) {
    const size_t row = text.find("| " + (dir_ / bag).string() + " |");
    EXPECT_NE(row, std::string::npos) << text;
    size_t at = row;
    for (int bar = 1; bar < 5; ++bar) at = text.find('|', at + 1);
    return std::stod(text.substr(at + 1));
  };
  const double jumped = 100.0 * jumps / steps;
  EXPECT_LT(share("reference.bag"), 0.2) << text;
  EXPECT_NEAR(share("jumps.bag"), jumped + share("reference.bag"), 0.2) << text;
  EXPECT_NE(run((dir_ / "reference.bag").string() + " --dims 4", &text), 0);
  EXPECT_NE(text.find("--dims [4] outside the observation's 0..3"), std::string::npos) << text;
  // --near counts states within the margin of a bound: every one for bounds a margin covers,
  // none for bounds far outside the maze.
  ASSERT_EQ(run((dir_ / "reference.bag").string() + " --near 0:-100:100 --margin 200", &text), 0);
  EXPECT_NE(text.find("| 100.0% |"), std::string::npos) << text;
  ASSERT_EQ(run((dir_ / "reference.bag").string() + " --near 1:-100:100", &text), 0);
  EXPECT_NE(text.find("| 0.0% |"), std::string::npos) << text;
  EXPECT_NE(run((dir_ / "reference.bag").string() + " --near 9:0:1", &text), 0);
  EXPECT_NE(text.find("--near [9] outside"), std::string::npos) << text;
}
