#include "hmd_sim/scenes/maze2d/maze_plot.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace hmd_sim {

MazePlot::MazePlot(const MazeLayout& layout, int pixels_per_cell)
    : goal_(layout.goalCell()), ppc_(pixels_per_cell), margin_top_(36) {
  image_ = cv::Mat(layout.rows() * ppc_ + margin_top_, layout.cols() * ppc_, CV_8UC3,
                   cv::Scalar(255, 255, 255));
  for (int r = 0; r < layout.rows(); ++r) {
    for (int c = 0; c < layout.cols(); ++c) {
      if (!layout.isWall({r, c})) continue;
      cv::rectangle(image_, cv::Rect(c * ppc_, margin_top_ + r * ppc_, ppc_, ppc_),
                    cv::Scalar(70, 60, 60), cv::FILLED);
    }
  }
  drawGoal();
}

void MazePlot::drawGoal() {
  cv::circle(image_, toPixel({static_cast<double>(goal_.row), static_cast<double>(goal_.col)}),
             ppc_ / 2, cv::Scalar(80, 200, 80), 2, cv::LINE_AA);
}

void MazePlot::fillCell(const Cell& cell, const cv::Scalar& colour) {
  cv::rectangle(
      image_, cv::Rect(cell.col * ppc_ + 1, margin_top_ + cell.row * ppc_ + 1, ppc_ - 2, ppc_ - 2),
      colour, cv::FILLED);
  drawGoal();
}

cv::Point MazePlot::toPixel(const cv::Point2d& xy) const {
  return {static_cast<int>(std::lround((xy.y + 0.5) * ppc_)),
          static_cast<int>(std::lround((xy.x + 0.5) * ppc_)) + margin_top_};
}

void MazePlot::drawPath(const std::vector<cv::Point2d>& xy, const cv::Scalar& colour,
                        int thickness) {
  std::vector<cv::Point> pixels;
  pixels.reserve(xy.size());
  for (const auto& p : xy) pixels.push_back(toPixel(p));
  cv::polylines(image_, pixels, false, colour, thickness, cv::LINE_AA);
}

void MazePlot::drawTrajectory(const TrajectoryRecord& record, const cv::Scalar& colour,
                              int thickness) {
  std::vector<cv::Point2d> xy;
  for (int t = 0; t < record.length(); ++t) {
    const float* s = record.observationAt(t);
    xy.emplace_back(s[0], s[1]);
  }
  drawPath(xy, colour, thickness);
  if (!xy.empty()) {
    drawMarker(xy.front(), colour, 4);
    cv::drawMarker(image_, toPixel(xy.back()), colour, cv::MARKER_TILTED_CROSS, 10, 2);
  }
}

void MazePlot::drawMarker(const cv::Point2d& xy, const cv::Scalar& colour, int radius_px) {
  cv::circle(image_, toPixel(xy), radius_px, colour, cv::FILLED, cv::LINE_AA);
}

void MazePlot::drawTitle(const std::string& text) {
  cv::putText(image_, text, cv::Point(8, 25), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

void MazePlot::save(const std::string& path) const {
  if (!cv::imwrite(path, image_)) throw std::runtime_error(path + ": could not write the PNG");
}

}  // namespace hmd_sim
