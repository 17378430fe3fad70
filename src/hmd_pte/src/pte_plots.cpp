#include "hmd_pte/pte_plots.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "hmd_pte/pte_run.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/line_chart.h"

namespace hmd_pte {

void plotLengthHistograms(const std::vector<RoundStats>& rounds, const std::string& title,
                          const std::string& path) {
  hmd_sim::LineChart chart(title, "trajectory length (steps)", "share of trajectories (%)");
  for (const auto& r : rounds) {
    const auto& h = r.dataset.histogram;
    if (r.dataset.trajectories == 0) continue;
    hmd_sim::LineChart::Series s;
    s.label = r.round == 0 ? "base D0" : "round " + std::to_string(r.round);
    s.colour = hmd_sim::plotPalette(r.round);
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

void plotReturnPerStepHistograms(const std::vector<std::vector<double>>& per_round,
                                 const std::string& title, const std::string& path) {
  constexpr int kBins = 30;
  double lo = std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::lowest();
  for (const auto& values : per_round) {
    for (const double v : values) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  hmd_sim::LineChart chart(title, "return per step", "share of trajectories (%)");
  if (hi >= lo) {
    const double width = hi > lo ? (hi - lo) / kBins : 1.0;
    for (size_t r = 0; r < per_round.size(); ++r) {
      const auto& values = per_round[r];
      if (values.empty()) continue;
      std::vector<int64_t> counts(kBins, 0);
      for (const double v : values) {
        ++counts[static_cast<size_t>(std::clamp(static_cast<int>((v - lo) / width), 0, kBins - 1))];
      }
      hmd_sim::LineChart::Series s;
      s.label = r == 0 ? "base D0" : "round " + std::to_string(r);
      s.colour = hmd_sim::plotPalette(static_cast<int>(r));
      for (int i = 0; i < kBins; ++i) {
        s.points.emplace_back(lo + (i + 0.5) * width,
                              100.0 * static_cast<double>(counts[static_cast<size_t>(i)]) /
                                  static_cast<double>(values.size()));
      }
      chart.add(std::move(s));
    }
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
    hmd_sim::LineChart::Series l{label, {}, hmd_sim::plotPalette(colour), false};
    hmd_sim::LineChart::Series c{label, {}, hmd_sim::plotPalette(colour), false};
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
    u.colour = hmd_sim::plotPalette(colour++);
    coverage.add(std::move(u));
  }
  for (const auto& p : paper) {
    const cv::Scalar colour_ref = hmd_sim::plotPalette(colour++);
    lengths.add({p.label, {{static_cast<double>(p.round), p.mean_length}}, colour_ref, true});
    coverage.add({p.label, {{static_cast<double>(p.round), 100.0 * p.coverage}}, colour_ref, true});
  }
  cv::Mat image(480, 1400, CV_8UC3, cv::Scalar(255, 255, 255));
  lengths.draw(image, {0, 0, 700, 480});
  coverage.draw(image, {700, 0, 700, 480});
  hmd_sim::savePng(image, path);
}

std::vector<std::string> plotRun(const std::string& out_dir, const std::string& base_bag,
                                 const hmd_sim::SceneAdapter& scene, const std::string& label) {
  const std::vector<RoundStats> rounds = loadRunStats(out_dir);
  std::vector<std::string> written;
  std::vector<std::vector<double>> return_per_step;
  for (const auto& r : rounds) {
    char name[48];
    std::snprintf(name, sizeof(name), "/coverage-round-%02d.png", r.round);
    const std::string bag = r.round == 0 ? base_bag : roundBagPath(out_dir, r.round);
    const std::string title = r.round == 0 ? "base D0" : label + " r" + std::to_string(r.round);
    hmd_sim::DatasetPicture picture;
    picture.title = title;
    picture.coverage_map = true;
    const std::vector<hmd_sim::TrajectoryRecord> records = hmd_sim::readDatasetBag(bag);
    scene.plotDataset(records, picture, out_dir + name);
    written.push_back(out_dir + name);
    auto& values = return_per_step.emplace_back();
    for (const auto& record : records) {
      if (record.length() == 0) continue;
      double total = 0.0;
      for (const float reward : record.rewards) total += reward;
      values.push_back(total / record.length());
    }
  }
  plotReturnPerStepHistograms(return_per_step, label + ": return per step per round",
                              out_dir + "/return-per-step.png");
  written.push_back(out_dir + "/return-per-step.png");
  plotLengthHistograms(rounds, label + ": trajectory lengths per round", out_dir + "/lengths.png");
  written.push_back(out_dir + "/lengths.png");
  return written;
}

}  // namespace hmd_pte
