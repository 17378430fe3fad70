#include "hmd_sim/return_stats.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace hmd_sim {
namespace {

constexpr int kBins = 10;

struct Histogram {
  double low = 0.0, high = 1.0;
  std::vector<int64_t> counts = std::vector<int64_t>(kBins, 0);
};

Histogram histogram(const std::vector<double>& values) {
  Histogram h;
  if (values.empty()) return h;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  h.low = *lo;
  h.high = *hi > *lo ? *hi : *lo + 1.0;
  for (double v : values) {
    const int bin = std::min(kBins - 1, static_cast<int>((v - h.low) / (h.high - h.low) * kBins));
    ++h.counts[static_cast<size_t>(bin)];
  }
  return h;
}

std::string textHistogram(const std::string& name, const std::vector<double>& values) {
  const Histogram h = histogram(values);
  const int64_t peak = *std::max_element(h.counts.begin(), h.counts.end());
  std::ostringstream out;
  out << name << ":\n";
  for (int b = 0; b < kBins; ++b) {
    const double from = h.low + (h.high - h.low) * b / kBins;
    const double to = h.low + (h.high - h.low) * (b + 1) / kBins;
    char line[96];
    std::snprintf(line, sizeof(line), "  [%10.2f, %10.2f) %8lld ", from, to,
                  static_cast<long long>(h.counts[static_cast<size_t>(b)]));
    const auto bar =
        peak > 0 ? static_cast<size_t>(40 * h.counts[static_cast<size_t>(b)] / peak) : 0;
    out << line << std::string(bar, '#') << "\n";
  }
  return out.str();
}

void drawHistogram(cv::Mat& image, const cv::Rect& area, const std::string& name,
                   const std::vector<double>& values) {
  const Histogram h = histogram(values);
  const int64_t peak = std::max<int64_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const int left = area.x + 10;
  const int bottom = area.y + area.height - 40;
  const int width = area.width - 20;
  const int height = area.height - 80;
  for (int b = 0; b < kBins; ++b) {
    const int x0 = left + width * b / kBins;
    const int x1 = left + width * (b + 1) / kBins - 2;
    const int bar = static_cast<int>(height * h.counts[static_cast<size_t>(b)] / peak);
    cv::rectangle(image, cv::Point(x0, bottom - bar), cv::Point(x1, bottom),
                  cv::Scalar(200, 140, 60), cv::FILLED);
  }
  cv::line(image, cv::Point(left, bottom), cv::Point(left + width, bottom), cv::Scalar(0, 0, 0));
  char range[64];
  std::snprintf(range, sizeof(range), "%.1f", h.low);
  cv::putText(image, range, cv::Point(left, bottom + 18), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::snprintf(range, sizeof(range), "%.1f", h.high);
  cv::putText(image, range, cv::Point(left + width - 60, bottom + 18), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(image, name, cv::Point(left, area.y + 25), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

}  // namespace

ReturnStats computeReturnStats(const std::vector<TrajectoryRecord>& records,
                               const ReferenceScores& reference) {
  ReturnStats stats;
  if (records.empty()) return stats;
  stats.scene = records.front().scene;
  stats.segments = std::all_of(records.begin(), records.end(), [](const TrajectoryRecord& r) {
    return r.source == TrajectorySource::kSegment;
  });
  for (const TrajectoryRecord& r : records) {
    double total = 0.0;
    for (float reward : r.rewards) total += reward;
    ++stats.trajectories;
    stats.steps += r.length();
    stats.terminated += r.terminated ? 1 : 0;
    stats.truncated += r.truncated ? 1 : 0;
    stats.lengths.push_back(r.length());
    stats.returns.push_back(total);
    stats.normalized.push_back(reference.normalize(total));
    stats.return_per_step.push_back(total / r.length());
  }
  const auto n = static_cast<double>(stats.trajectories);
  stats.mean_length = static_cast<double>(stats.steps) / n;
  for (size_t i = 0; i < stats.returns.size(); ++i) {
    stats.mean_return += stats.returns[i] / n;
    stats.mean_normalized += stats.normalized[i] / n;
  }
  return stats;
}

std::string formatReturnStats(const ReturnStats& stats) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: %lld %s, %lld steps, mean length %.1f, %lld terminated, %lld truncated\n"
                "mean return %.2f",
                stats.scene.c_str(), static_cast<long long>(stats.trajectories),
                stats.segments ? "segments" : "episodes", static_cast<long long>(stats.steps),
                stats.mean_length, static_cast<long long>(stats.terminated),
                static_cast<long long>(stats.truncated), stats.mean_return);
  out << line;
  if (!stats.segments) {
    std::snprintf(line, sizeof(line), ", mean normalized return %.1f (the dataset's own score)",
                  stats.mean_normalized);
    out << line;
  }
  out << "\n" << textHistogram("length", stats.lengths) << textHistogram("return", stats.returns);
  out << (stats.segments ? textHistogram("return per step", stats.return_per_step)
                         : textHistogram("normalized return", stats.normalized));
  return out.str();
}

void plotReturnStats(const ReturnStats& stats, const std::string& title, const std::string& path) {
  const int panel = 360;
  cv::Mat image(340, 3 * panel, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, title, cv::Point(10, 25), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
  drawHistogram(image, cv::Rect(0, 40, panel, 300), "episode length", stats.lengths);
  drawHistogram(image, cv::Rect(panel, 40, panel, 300), "return", stats.returns);
  if (stats.segments) {
    drawHistogram(image, cv::Rect(2 * panel, 40, panel, 300), "return per step",
                  stats.return_per_step);
  } else {
    drawHistogram(image, cv::Rect(2 * panel, 40, panel, 300), "normalized return",
                  stats.normalized);
  }
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the PNG");
}

}  // namespace hmd_sim
