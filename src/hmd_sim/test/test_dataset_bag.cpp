#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hmd_sim/collector.h"
#include "hmd_sim/dataset_bag.h"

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
    hmd_sim::CollectConfig config;
    config.scene = "maze2d-umaze";
    config.kind = hmd_sim::CollectKind::kStandard;
    config.transitions = 5000;
    config.seed = seed;
    return hmd_sim::collect(config);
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
