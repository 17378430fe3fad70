#include "hmd_sim/ros/path_markers.h"

namespace hmd_sim {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

visualization_msgs::Marker pathMarker(const std::vector<Eigen::Vector3d>& points,
                                      const std::string& frame_id, const std::string& ns, int id,
                                      const std_msgs::ColorRGBA& colour) {
  visualization_msgs::Marker line;
  line.header.frame_id = frame_id;
  line.ns = ns;
  line.id = id;
  line.type = visualization_msgs::Marker::LINE_STRIP;
  line.action = visualization_msgs::Marker::ADD;
  line.pose.orientation.w = 1.0;
  line.scale.x = 0.04;
  line.color = colour;
  for (const Eigen::Vector3d& point : points) {
    geometry_msgs::Point p;
    p.x = point.x();
    p.y = point.y();
    p.z = point.z();
    line.points.push_back(p);
  }
  return line;
}

}  // namespace hmd_sim
