#include "hmd_pte/pte_plots.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "hmd_pte/pte_run.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/line_chart.h"
#include "hmd_sim/maze_plot.h"

namespace hmd_pte {

void plotCoverageMap(const hmd_sim::MazeLayout& layout,
                     const std::vector<hmd_sim::TrajectoryRecord>& records,
                     const std::string& title, const std::string& path) {
  constexpr int kPixelsPerCell = 40;
  hmd_sim::MazePlot plot(layout, kPixelsPerCell);
  const std::vector<bool> covered = hmd_sim::coveredCellPairs(records, layout);
  const auto& cells = layout.freeCells();
  const size_t n = cells.size();
  for (size_t a = 0; a < n; ++a) {
    size_t reached = 0;
    for (size_t b = 0; b < n; ++b) reached += covered[a * n + b] ? 1 : 0;
    const double share = n > 1 ? static_cast<double>(reached) / static_cast<double>(n - 1) : 0.0;
    // White to dark green (BGR).
    const cv::Scalar colour(255 - 205 * share, 255 - 95 * share, 255 - 205 * share);
    plot.fillCell(cells[a], colour);
  }
  std::vector<const hmd_sim::TrajectoryRecord*> longest;
  longest.reserve(records.size());
  for (const auto& r : records) longest.push_back(&r);
  const size_t shown = std::min<size_t>(3, longest.size());
  std::partial_sort(longest.begin(), longest.begin() + static_cast<std::ptrdiff_t>(shown),
                    longest.end(),
                    [](const auto* a, const auto* b) { return a->length() > b->length(); });
  for (size_t i = 0; i < shown; ++i) {
    plot.drawTrajectory(*longest[i], hmd_sim::MazePlot::palette(static_cast<int>(i)), 2);
  }
  const hmd_sim::DatasetStats stats = hmd_sim::computeDatasetStats(records, layout);
  char line[200];
  std::snprintf(line, sizeof(line), "%s: %.1f%% covered, mean length %.0f", title.c_str(),
                100.0 * stats.coverage, stats.mean_length);
  plot.drawTitle(line);
  plot.save(path);
}

void plotLengthHistograms(const std::vector<RoundStats>& rounds, const std::string& title,
                          const std::string& path) {
  hmd_sim::LineChart chart(title, "trajectory length (steps)", "share of trajectories (%)");
  for (const auto& r : rounds) {
    const auto& h = r.dataset.histogram;
    if (r.dataset.trajectories == 0) continue;
    hmd_sim::LineChart::Series s;
    s.label = r.round == 0 ? "base D0" : "round " + std::to_string(r.round);
    s.colour = hmd_sim::MazePlot::palette(r.round);
    for (size_t i = 0; i < h.counts.size(); ++i) {
      const double centre = h.first_bin + (static_cast<double>(i) + 0.5) * h.bin_width;
      s.points.emplace_back(centre, 100.0 * static_cast<double>(h.counts[i]) /
                                        static_cast<double>(r.dataset.trajectories));
    }
    chart.add(std::move(s));
  }
  cv::Mat image(480, 800, CV_8UC3, cv::Scalar(255, 255, 255));
  chart.draw(image, {0, 0, image.cols, image.rows});
  hmd_sim::savePng(image, path);
}

void plotPteCurves(const std::vector<std::pair<std::string, std::vector<RoundStats>>>& runs,
                   const std::vector<PaperPoint>& paper, const std::string& title,
                   const std::string& path) {
  hmd_sim::LineChart lengths(title + ": mean length", "round", "mean length (steps)");
  hmd_sim::LineChart coverage(title + ": start-goal coverage", "round", "coverage (%)");
  int colour = 0;
  std::vector<hmd_sim::LineChart::Series> unions;
  for (const auto& [label, rounds] : runs) {
    hmd_sim::LineChart::Series l{label, {}, hmd_sim::MazePlot::palette(colour), false};
    hmd_sim::LineChart::Series c{label, {}, hmd_sim::MazePlot::palette(colour), false};
    hmd_sim::LineChart::Series u{label + ", rounds 1..r", {}, {}, false};
    ++colour;
    for (const auto& r : rounds) {
      l.points.emplace_back(r.round, r.dataset.mean_length);
      c.points.emplace_back(r.round, 100.0 * r.dataset.coverage);
      if (r.union_coverage >= 0.0) u.points.emplace_back(r.round, 100.0 * r.union_coverage);
    }
    lengths.add(std::move(l));
    coverage.add(std::move(c));
    // Runs written before the union was recorded have no such line.
    if (u.points.size() == rounds.size()) unions.push_back(std::move(u));
  }
  for (auto& u : unions) {
    u.colour = hmd_sim::MazePlot::palette(colour++);
    coverage.add(std::move(u));
  }
  for (const auto& p : paper) {
    const cv::Scalar colour_ref = hmd_sim::MazePlot::palette(colour++);
    lengths.add({p.label, {{static_cast<double>(p.round), p.mean_length}}, colour_ref, true});
    coverage.add({p.label, {{static_cast<double>(p.round), 100.0 * p.coverage}}, colour_ref, true});
  }
  cv::Mat image(480, 1400, CV_8UC3, cv::Scalar(255, 255, 255));
  lengths.draw(image, {0, 0, 700, 480});
  coverage.draw(image, {700, 0, 700, 480});
  hmd_sim::savePng(image, path);
}

std::vector<std::string> plotRun(const std::string& out_dir, const std::string& base_bag,
                                 const hmd_sim::MazeLayout& layout, const std::string& label) {
  const std::vector<RoundStats> rounds = loadRunStats(out_dir);
  std::vector<std::string> written;
  for (const auto& r : rounds) {
    char name[48];
    std::snprintf(name, sizeof(name), "/coverage-round-%02d.png", r.round);
    const std::string bag = r.round == 0 ? base_bag : roundBagPath(out_dir, r.round);
    const std::string title = r.round == 0 ? "base D0" : label + " r" + std::to_string(r.round);
    plotCoverageMap(layout, hmd_sim::readDatasetBag(bag), title, out_dir + name);
    written.push_back(out_dir + name);
  }
  plotLengthHistograms(rounds, label + ": trajectory lengths per round", out_dir + "/lengths.png");
  written.push_back(out_dir + "/lengths.png");
  return written;
}

}  // namespace hmd_pte
