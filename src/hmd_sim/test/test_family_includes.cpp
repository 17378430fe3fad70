// The layout rule that makes a scene family one folder plus a registration: outside the scenes/
// folders only scene_registry.cpp includes a family's headers, and no family includes another's.
// Tests may use a family's scenes as their fixtures, so test/ folders are exempt.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// "hmd_sim/scenes/<family>/" in an include line; the family is captured.
const std::regex kFamilyInclude(R"(#include\s+["<]hmd_sim/scenes/([a-z0-9_]+)/)");

// The family folder a source file lies in ("" outside any): the segment after "scenes/".
std::string familyOf(const std::string& path) {
  static const std::regex family_folder(R"(/scenes/([a-z0-9_]+)/)");
  std::smatch match;
  return std::regex_search(path, match, family_folder) ? match[1].str() : std::string();
}

std::vector<std::string> violations(const fs::path& source_root) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(source_root)) {
    const std::string path = entry.path().generic_string();
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    if (path.find("/test/") != std::string::npos) continue;
    const std::string registry = "/hmd_sim/src/scene_registry.cpp";
    if (path.size() >= registry.size() &&
        path.compare(path.size() - registry.size(), registry.size(), registry) == 0) {
      continue;
    }
    const std::string own = familyOf(path);
    const bool scenes_folder = path.find("/scenes/") != std::string::npos;
    std::ifstream in(entry.path());
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      std::smatch match;
      if (!std::regex_search(line, match, kFamilyInclude)) continue;
      const bool allowed = scenes_folder && (own.empty() || own == match[1].str());
      if (!allowed) found.push_back(path + ":" + std::to_string(number) + ": " + line);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

TEST(FamilyIncludes, OnlyTheRegistryAndTheFamiliesIncludeAFamilysHeaders) {
  const fs::path root(HMD_SOURCE_ROOT);
  ASSERT_TRUE(fs::exists(root / "hmd_sim" / "src" / "scene_registry.cpp")) << root;
  const std::vector<std::string> found = violations(root);
  std::string report;
  for (const auto& v : found) report += "\n  " + v;
  EXPECT_TRUE(found.empty()) << "family headers included outside their family:" << report;
}

TEST(FamilyIncludes, TheCheckSeesAViolation) {
  // A generic file including a family header, planted in a scratch tree, is reported.
  const fs::path scratch = fs::temp_directory_path() / "hmd_family_include_check";
  fs::remove_all(scratch);
  fs::create_directories(scratch / "hmd_planner" / "src");
  fs::create_directories(scratch / "hmd_sim" / "src" / "scenes" / "locomotion");
  std::ofstream(scratch / "hmd_planner" / "src" / "bad.cpp")
      << "#include \"hmd_sim/scenes/maze2d/maze2d_env.h\"\n";
  std::ofstream(scratch / "hmd_sim" / "src" / "scenes" / "locomotion" / "cross.cpp")
      << "#include \"hmd_sim/scenes/maze2d/maze_layout.h\"\n"
      << "#include \"hmd_sim/scenes/locomotion/locomotion_env.h\"\n";
  const std::vector<std::string> found = violations(scratch);
  fs::remove_all(scratch);
  ASSERT_EQ(found.size(), 2U);
  EXPECT_NE(found[0].find("bad.cpp"), std::string::npos);
  EXPECT_NE(found[1].find("cross.cpp:1"), std::string::npos);
}
