#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hmd_sim/scenes/maze2d/maze_layout.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! Draws mazes and trajectories with OpenCV in the layout text's orientation: the maze row index
//! (x) runs down the image and the column index (y) to the right, as in the scene files.
class MazePlot {
 public:
  explicit MazePlot(const MazeLayout& layout, int pixels_per_cell = 48);

  //! A polyline through (x, y) points.
  void drawPath(const std::vector<cv::Point2d>& xy, const cv::Scalar& colour, int thickness = 2);
  void drawTrajectory(const TrajectoryRecord& record, const cv::Scalar& colour, int thickness = 2);
  //! Fills a free cell (shading maps); the goal ring is redrawn on top.
  void fillCell(const Cell& cell, const cv::Scalar& colour);
  void drawMarker(const cv::Point2d& xy, const cv::Scalar& colour, int radius_px = 6);
  void drawTitle(const std::string& text);

  const cv::Mat& image() const { return image_; }
  //! Writes a PNG; throws std::runtime_error naming the path on failure.
  void save(const std::string& path) const;

 private:
  cv::Point toPixel(const cv::Point2d& xy) const;

  void drawGoal();

  Cell goal_;
  int ppc_;
  int margin_top_;
  cv::Mat image_;
};

}  // namespace hmd_sim
