#include "hmd_sim/ros/shape_markers.h"

namespace hmd_sim {
namespace {

geometry_msgs::Pose toPose(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation) {
  geometry_msgs::Pose pose;
  pose.position.x = position.x();
  pose.position.y = position.y();
  pose.position.z = position.z();
  pose.orientation.w = rotation.w();
  pose.orientation.x = rotation.x();
  pose.orientation.y = rotation.y();
  pose.orientation.z = rotation.z();
  return pose;
}

}  // namespace

void appendShapeMarkers(const std::vector<SceneShape>& shapes, const std::string& world_frame,
                        const std::string& ns, visualization_msgs::MarkerArray& markers) {
  int id = 0;
  for (const SceneShape& shape : shapes) {
    visualization_msgs::Marker marker;
    marker.header.frame_id = shape.body.empty() ? world_frame : shape.body;
    marker.ns = ns;
    marker.action = visualization_msgs::Marker::ADD;
    marker.frame_locked = !shape.body.empty();
    marker.color.r = shape.rgba[0];
    marker.color.g = shape.rgba[1];
    marker.color.b = shape.rgba[2];
    marker.color.a = shape.rgba[3];
    marker.pose = toPose(shape.position, shape.orientation);
    marker.scale.x = shape.extents.x();
    marker.scale.y = shape.extents.y();
    marker.scale.z = shape.extents.z();
    switch (shape.kind) {
      case SceneShape::Kind::kSphere:
      case SceneShape::Kind::kEllipsoid:
        marker.type = visualization_msgs::Marker::SPHERE;
        break;
      case SceneShape::Kind::kBox:
        marker.type = visualization_msgs::Marker::CUBE;
        break;
      case SceneShape::Kind::kPlane:
        marker.type = visualization_msgs::Marker::CUBE;
        marker.scale.z = 0.001;
        break;
      case SceneShape::Kind::kCylinder:
      case SceneShape::Kind::kCapsule:
        marker.type = visualization_msgs::Marker::CYLINDER;
        break;
    }
    marker.id = id++;
    markers.markers.push_back(marker);
    if (shape.kind != SceneShape::Kind::kCapsule) continue;
    // The capsule's caps: spheres of its diameter at both ends of the cylinder's axis (z).
    for (const double side : {-0.5, 0.5}) {
      visualization_msgs::Marker cap = marker;
      cap.type = visualization_msgs::Marker::SPHERE;
      cap.scale.z = shape.extents.x();
      const Eigen::Vector3d end =
          shape.position + shape.orientation * Eigen::Vector3d(0.0, 0.0, side * shape.extents.z());
      cap.pose = toPose(end, shape.orientation);
      cap.id = id++;
      markers.markers.push_back(cap);
    }
  }
}

}  // namespace hmd_sim
