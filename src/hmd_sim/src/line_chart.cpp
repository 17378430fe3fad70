#include "hmd_sim/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace hmd_sim {
namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about five ticks over span.
double tickStep(double span) {
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

std::string tickText(double value, double step) {
  char text[32];
  std::snprintf(text, sizeof(text), step >= 1.0 ? "%.0f" : (step >= 0.1 ? "%.1f" : "%.2f"), value);
  return text;
}

}  // namespace

LineChart::LineChart(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void LineChart::draw(cv::Mat& image, const cv::Rect& region) const {
  double x0 = std::numeric_limits<double>::max();
  double x1 = std::numeric_limits<double>::lowest();
  double y1 = 0.0;
  for (const auto& s : series_) {
    for (const auto& p : s.points) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  }
  if (x0 > x1) x0 = 0.0, x1 = 1.0;
  if (x1 - x0 < 1e-9) x1 = x0 + 1.0;
  if (y1 <= 0.0) y1 = 1.0;
  const double y_step = tickStep(y1);
  y1 = std::ceil(y1 * 1.05 / y_step) * y_step;
  const double x_step = std::max(tickStep(x1 - x0), 1.0);

  const cv::Rect plot(region.x + 70, region.y + 36, region.width - 90, region.height - 86);
  auto px = [&](const cv::Point2d& p) {
    return cv::Point(plot.x + static_cast<int>((p.x - x0) / (x1 - x0) * plot.width),
                     plot.y + plot.height - static_cast<int>(p.y / y1 * plot.height));
  };
  for (double y = 0.0; y <= y1 + 1e-9; y += y_step) {
    const cv::Point a = px({x0, y});
    cv::line(image, a, {plot.x + plot.width, a.y}, kGrid, 1);
    cv::putText(image, tickText(y, y_step), {region.x + 8, a.y + 5}, kFont, 0.45, kInk, 1,
                cv::LINE_AA);
  }
  for (double x = std::ceil(x0 / x_step) * x_step; x <= x1 + 1e-9; x += x_step) {
    const cv::Point a = px({x, 0.0});
    cv::line(image, a, {a.x, a.y + 5}, kInk, 1);
    cv::putText(image, tickText(x, x_step), {a.x - 8, a.y + 22}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  }
  cv::rectangle(image, plot, kInk, 1);
  cv::putText(image, title_, {region.x + 70, region.y + 24}, kFont, 0.6, kInk, 1, cv::LINE_AA);
  cv::putText(image, x_label_, {plot.x + plot.width / 2 - 40, region.y + region.height - 14}, kFont,
              0.5, kInk, 1, cv::LINE_AA);
  cv::putText(image, y_label_, {plot.x + 6, plot.y + 16}, kFont, 0.45, kInk, 1, cv::LINE_AA);

  int legend_y = plot.y + 36;
  for (const auto& s : series_) {
    std::vector<cv::Point> pts;
    for (const auto& p : s.points) pts.push_back(px(p));
    if (!s.markers_only && pts.size() > 1) {
      cv::polylines(image, pts, false, s.colour, 2, cv::LINE_AA);
    }
    for (const auto& p : pts) {
      if (s.markers_only) {
        cv::drawMarker(image, p, s.colour, cv::MARKER_STAR, 14, 2, cv::LINE_AA);
      } else {
        cv::circle(image, p, 3, s.colour, cv::FILLED, cv::LINE_AA);
      }
    }
    const cv::Point key(plot.x + 12, legend_y);
    if (s.markers_only) {
      cv::drawMarker(image, key + cv::Point(10, 0), s.colour, cv::MARKER_STAR, 12, 2);
    } else {
      cv::line(image, key, key + cv::Point(20, 0), s.colour, 2, cv::LINE_AA);
    }
    cv::putText(image, s.label, key + cv::Point(28, 5), kFont, 0.45, kInk, 1, cv::LINE_AA);
    legend_y += 20;
  }
}

void savePng(const cv::Mat& image, const std::string& path) {
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the PNG");
}

cv::Scalar plotPalette(int i) {
  const double hue = std::fmod(i * 0.618033988749895, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 200, 220));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

}  // namespace hmd_sim
