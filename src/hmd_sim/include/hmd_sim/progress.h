#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace hmd_sim {

//! A one-line progress report with rate and ETA, redrawn at most every `interval` seconds.
class ProgressLine {
 public:
  ProgressLine(std::ostream& out, std::string label, int64_t total, std::string unit,
               double interval = 0.5);
  void update(int64_t done);
  void finish(int64_t done);
  double elapsedSeconds() const;

 private:
  void draw(int64_t done, bool final);

  std::ostream& out_;
  std::string label_;
  int64_t total_;
  std::string unit_;
  double interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hmd_sim
