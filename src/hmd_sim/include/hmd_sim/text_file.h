#pragma once

#include <string>

namespace hmd_sim {

//! Writes `text` to `path` atomically (a temporary file beside it, then rename), so a reader never
//! sees half a file and a killed writer leaves the old file or none; std::runtime_error names the
//! file when it cannot be written.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace hmd_sim
