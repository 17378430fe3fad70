#include "hmd_sim/text_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hmd_sim {

void writeTextAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error(tmp + ": could not write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace hmd_sim
