#include "hmd_sim/maze_markers.h"

#include "hmd_sim/maze2d_env.h"

namespace hmd_sim {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

visualization_msgs::Marker wallMarker(const MazeLayout& layout, const std::string& frame_id) {
  visualization_msgs::Marker walls;
  // Stamp 0 asks rviz for the latest transform, whatever clock it runs on.
  walls.header.frame_id = frame_id;
  walls.ns = "walls";
  walls.type = visualization_msgs::Marker::CUBE_LIST;
  walls.action = visualization_msgs::Marker::ADD;
  walls.pose.orientation.w = 1.0;
  walls.scale.x = 1.0;
  walls.scale.y = 1.0;
  walls.scale.z = 2.0 * Maze2dPhysics::kWallHalfHeight;
  walls.color = rgba(0.4F, 0.4F, 0.45F, 1.0F);
  for (int r = 0; r < layout.rows(); ++r) {
    for (int c = 0; c < layout.cols(); ++c) {
      if (!layout.isWall({r, c})) continue;
      const Eigen::Vector2d centre = cellCenter({r, c});
      geometry_msgs::Point point;
      point.x = centre.x();
      point.y = centre.y();
      walls.points.push_back(point);
    }
  }
  return walls;
}

visualization_msgs::Marker trajectoryMarker(const TrajectoryRecord& record,
                                            const std::string& frame_id, const std::string& ns,
                                            int id, const std_msgs::ColorRGBA& colour) {
  visualization_msgs::Marker line;
  line.header.frame_id = frame_id;
  line.ns = ns;
  line.id = id;
  line.type = visualization_msgs::Marker::LINE_STRIP;
  line.action = visualization_msgs::Marker::ADD;
  line.pose.orientation.w = 1.0;
  line.scale.x = 0.04;
  line.color = colour;
  for (int t = 0; t < record.length(); ++t) {
    const float* s = record.observationAt(t);
    geometry_msgs::Point p;
    p.x = s[0];
    p.y = s[1];
    p.z = 0.05;
    line.points.push_back(p);
  }
  return line;
}

}  // namespace hmd_sim
