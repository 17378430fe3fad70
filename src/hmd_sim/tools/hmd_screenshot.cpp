// Saves what an X display shows as a PNG: the whole screen, or the first top-level window whose
// title contains --window (rviz under Xvfb has no window manager, so a window is its own frame).
// `hmd_screenshot --out FILE.png [--window TITLE] [--wait 30]` on $DISPLAY; --wait is how many
// seconds to wait for that window to appear and be mapped.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "hmd_sim/cli_args.h"

namespace {

struct ScreenRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

std::optional<std::string> windowTitle(Display* display, Window window) {
  char* name = nullptr;
  if (XFetchName(display, window, &name) == 0 || name == nullptr) return std::nullopt;
  std::string title(name);
  XFree(name);
  return title;
}

//! Depth-first over the window tree: Qt maps its top-level window below a wrapper.
std::optional<ScreenRect> findWindow(Display* display, Window window, const std::string& needle) {
  XWindowAttributes attributes;
  if (XGetWindowAttributes(display, window, &attributes) != 0 &&
      attributes.map_state == IsViewable) {
    const auto title = windowTitle(display, window);
    if (title && title->find(needle) != std::string::npos) {
      Window child = 0;
      int x = 0;
      int y = 0;
      XTranslateCoordinates(display, window, DefaultRootWindow(display), 0, 0, &x, &y, &child);
      return ScreenRect{x, y, attributes.width, attributes.height};
    }
  }
  Window root = 0;
  Window parent = 0;
  Window* children = nullptr;
  unsigned int count = 0;
  if (XQueryTree(display, window, &root, &parent, &children, &count) == 0) return std::nullopt;
  std::optional<ScreenRect> found;
  for (unsigned int i = 0; i < count && !found; ++i) {
    found = findWindow(display, children[i], needle);
  }
  if (children != nullptr) XFree(children);
  return found;
}

//! Clips a region to the screen so XGetImage never reads outside the root window.
ScreenRect clip(ScreenRect r, int screen_width, int screen_height) {
  const int x0 = std::max(0, r.x);
  const int y0 = std::max(0, r.y);
  const int x1 = std::min(screen_width, r.x + r.width);
  const int y1 = std::min(screen_height, r.y + r.height);
  if (x1 <= x0 || y1 <= y0) throw std::runtime_error("the window lies outside the screen");
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Mat capture(Display* display, const ScreenRect& r) {
  XImage* image =
      XGetImage(display, DefaultRootWindow(display), r.x, r.y, static_cast<unsigned>(r.width),
                static_cast<unsigned>(r.height), AllPlanes, ZPixmap);
  if (image == nullptr) throw std::runtime_error("XGetImage failed");
  cv::Mat bgr(r.height, r.width, CV_8UC3);
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const unsigned long pixel = XGetPixel(image, x, y);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(pixel & image->blue_mask),
                                          static_cast<uchar>((pixel & image->green_mask) >> 8),
                                          static_cast<uchar>((pixel & image->red_mask) >> 16));
    }
  }
  XDestroyImage(image);
  return bgr;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const hmd_sim::CliArgs args(argc, argv, {"out", "window", "wait"});
    const std::string out = args.requiredText("out");
    const std::string needle = args.text("window", "");
    const double wait = args.real("wait", 30.0, 0.0, 3600.0);
    Display* display = XOpenDisplay(nullptr);
    if (display == nullptr) {
      throw std::runtime_error("cannot open the X display (is DISPLAY set and the server up?)");
    }
    const int screen = DefaultScreen(display);
    if (DefaultDepth(display, screen) < 24) {
      throw std::runtime_error("the display must have a depth of 24 bits (Xvfb -screen 0 WxHx24)");
    }
    const int screen_width = DisplayWidth(display, screen);
    const int screen_height = DisplayHeight(display, screen);
    ScreenRect region{0, 0, screen_width, screen_height};
    if (!needle.empty()) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait);
      std::optional<ScreenRect> found;
      while (!(found = findWindow(display, DefaultRootWindow(display), needle)) &&
             std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
      if (!found) {
        throw std::runtime_error("--window: no mapped window titled '*" + needle + "*' after " +
                                 std::to_string(wait) + " s");
      }
      region = clip(*found, screen_width, screen_height);
    }
    const cv::Mat image = capture(display, region);
    XCloseDisplay(display);
    const std::string tmp = out + ".tmp.png";
    if (!cv::imwrite(tmp, image) || std::rename(tmp.c_str(), out.c_str()) != 0) {
      throw std::runtime_error(out + ": could not write the PNG");
    }
    std::printf("wrote %s (%dx%d)\n", out.c_str(), region.width, region.height);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_screenshot: %s\n", e.what());
    return 1;
  }
}
