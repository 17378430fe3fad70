#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace hmd_sim {

//! One panel of lines and markers with axes, ticks, a title and a legend, drawn with OpenCV
//! into a region of an image (several charts can share one PNG).
class LineChart {
 public:
  struct Series {
    std::string label;
    std::vector<cv::Point2d> points;
    cv::Scalar colour;
    bool markers_only = false;  //!< reference points (e.g. the paper's) instead of a line
  };

  LineChart(std::string title, std::string x_label, std::string y_label);
  void add(Series series) { series_.push_back(std::move(series)); }
  //! Draws into `region` of `image` (a white canvas is the caller's).
  void draw(cv::Mat& image, const cv::Rect& region) const;

 private:
  std::string title_;
  std::string x_label_;
  std::string y_label_;
  std::vector<Series> series_;
};

//! A distinct colour (BGR) for index i: golden-ratio hue steps, so neighbours differ.
cv::Scalar plotPalette(int i);

//! Writes a PNG; throws std::runtime_error naming the path on failure.
void savePng(const cv::Mat& image, const std::string& path);

}  // namespace hmd_sim
