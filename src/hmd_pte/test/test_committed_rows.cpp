#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

// The committed tables' numbers hold only while the committed models, run by today's code, score
// what their JSONs say: scripts/check-rows reruns each row's first seed with the JSON's own
// protocol and compares score, length and the first plan's free-step share.
class CommittedRows : public ::testing::Test {
 protected:
  static fs::path repo() { return fs::canonical(HMD_SOURCE_DIR).parent_path().parent_path(); }

  // Runs scripts/check-rows with `args`; returns the exit status and the output in `log`.
  static int checkRows(const std::string& args, std::string* log) {
    const fs::path log_file =
        fs::temp_directory_path() / ("hmd_check_rows_" + std::to_string(::getpid()) + ".log");
    const std::string command = "python3 " + (repo() / "scripts" / "check-rows").string() + " " +
                                args + " > " + log_file.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log_file);
    std::stringstream text;
    text << in.rdbuf();
    *log = text.str();
    fs::remove(log_file);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  static std::string shippedLarge() {
    return (repo() / "src" / "hmd_planner" / "models" / "maze2d-large-hmd").string();
  }
};

}  // namespace

// Every committed HM-Diffuser-X row (Maze2D, locomotion, Kitchen) and the shipped Large
// HM-Diffuser repeat their committed first seed.
TEST_F(CommittedRows, EveryHmdRowAndTheShippedLargeModelRepeatTheirFirstSeed) {
  std::string log;
  const std::string json = (repo() / "docs" / "eval-maze2d-large-hmd-single-200.json").string();
  EXPECT_EQ(checkRows("--rows hmd-x --pair " + shippedLarge() + " " + json, &log), 0) << log;
  EXPECT_NE(log.find(", 0 differ,"), std::string::npos) << log;
  for (const char* table :
       {"maze2d-large hmd-x", "walker2d-medium hmd-x", "kitchen-mixed hmd-x", "maze2d-large-hmd"}) {
    EXPECT_NE(log.find(std::string("reproduced  ") + table), std::string::npos) << table << log;
  }
}

// A JSON whose score no longer matches is reported by row and seed, with exit status 1.
TEST_F(CommittedRows, AScoreThatNoLongerMatchesIsReported) {
  const fs::path json = fs::temp_directory_path() /
                        ("hmd_check_rows_" + std::to_string(::getpid()) + "_changed.json");
  {
    std::ifstream in(repo() / "docs" / "eval-maze2d-large-hmd-single-200.json");
    std::stringstream text;
    text << in.rdbuf();
    std::string committed = text.str();
    const std::string score = "\"score\": -2.506640727";
    const size_t at = committed.find(score);
    ASSERT_NE(at, std::string::npos) << "seed 0's committed score changed: update this test";
    committed.replace(at, score.size(), "\"score\": 12.5");
    std::ofstream(json) << committed;
  }
  std::string log;
  EXPECT_EQ(checkRows("--rows none --pair " + shippedLarge() + " " + json.string(), &log), 1)
      << log;
  EXPECT_NE(log.find("seed 0's score is -2.50664, committed 12.5"), std::string::npos) << log;
  fs::remove(json);
}

TEST_F(CommittedRows, BadArgumentsNameWhatIsWrong) {
  std::string log;
  EXPECT_EQ(checkRows("--seeds 0", &log), 2);
  EXPECT_NE(log.find("--seeds is '0': expected a positive integer"), std::string::npos) << log;
  EXPECT_EQ(checkRows("--pair /nonexistent docs.json", &log), 2);
  EXPECT_NE(log.find("--pair: '/nonexistent' has no planner.yaml"), std::string::npos) << log;
  EXPECT_EQ(checkRows("--rows none", &log), 2);
  EXPECT_NE(log.find("nothing to check"), std::string::npos) << log;
  EXPECT_EQ(checkRows("--verbose", &log), 2);
  EXPECT_NE(log.find("unknown flag '--verbose'"), std::string::npos) << log;
}
