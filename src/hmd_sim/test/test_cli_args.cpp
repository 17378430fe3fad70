#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hmd_sim/cli_args.h"

namespace {

hmd_sim::CliArgs parse(std::vector<std::string> words) {
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  return hmd_sim::CliArgs(static_cast<int>(argv.size()), argv.data(), {"data", "seeds"});
}

}  // namespace

TEST(CliArgs, RequiredListSplitsOnCommasAndRefusesEmptyItemsNamingTheFlag) {
  EXPECT_EQ(parse({"tool", "--data", "a.bag,b.bag"}).requiredList("data"),
            (std::vector<std::string>{"a.bag", "b.bag"}));
  EXPECT_EQ(parse({"tool", "--data", "a.bag"}).requiredList("data"),
            std::vector<std::string>{"a.bag"});
  for (const char* bad : {"a.bag,", ",a.bag", "a.bag,,b.bag"}) {
    try {
      parse({"tool", "--data", bad}).requiredList("data");
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--data"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse({"tool"}).requiredList("data"), std::invalid_argument);
  EXPECT_THROW(parse({"tool", "--colour", "red"}), std::invalid_argument);
  EXPECT_THROW(parse({"tool", "--seeds", "x"}).integer("seeds", 1, 1, 10), std::invalid_argument);
}
