#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// Every model directory under src/ whose config.yaml says `kind: <kind>` (planners, PTE models,
// test fixtures), for tests that check a fast path against every model the repository ships.
// Needs HMD_SOURCE_DIR (the package's source folder), which the test target defines.
inline std::vector<std::filesystem::path> shippedModelDirs(const std::string& kind) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  const fs::path src = fs::canonical(HMD_SOURCE_DIR).parent_path();
  const std::string wanted = "kind: " + kind;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    if (entry.path().filename() != "config.yaml") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line == wanted) {
        dirs.push_back(entry.path().parent_path());
        break;
      }
    }
  }
  return dirs;
}
