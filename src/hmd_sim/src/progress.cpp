#include "hmd_sim/progress.h"

#include <algorithm>
#include <cstdio>

namespace hmd_sim {

ProgressLine::ProgressLine(std::ostream& out, std::string label, int64_t total, std::string unit,
                           double interval)
    : out_(out),
      label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      interval_(interval),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(int64_t done) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  draw(done, false);
}

void ProgressLine::finish(int64_t done) { draw(done, true); }

void ProgressLine::draw(int64_t done, bool final) {
  const double elapsed = elapsedSeconds();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  // Work done in whole pieces (base trajectories) may overshoot the total by the last piece.
  const double eta =
      rate > 0 ? static_cast<double>(std::max<int64_t>(0, total_ - done)) / rate : 0.0;
  char line[256];
  std::snprintf(
      line, sizeof(line), "\r%s: %lld/%lld %s (%5.1f%%) %.0f %s/s, %s %.1f s", label_.c_str(),
      static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(),
      total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0, rate,
      unit_.c_str(), final ? "elapsed" : "ETA", final ? elapsed : eta);
  out_ << line << (final ? "\n" : "") << std::flush;
}

}  // namespace hmd_sim
