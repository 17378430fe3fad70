#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace hmd_sim {

//! A primitive shape fixed in a body's frame: what rviz draws of a scene. ROS-free, so that the
//! library describes the scene and the node only translates shapes into markers.
struct SceneShape {
  enum class Kind { kSphere, kCapsule, kBox, kCylinder, kEllipsoid, kPlane };
  Kind kind = Kind::kBox;
  std::string name;  //!< the geom's name, or "geom_<id>"
  std::string body;  //!< the body whose frame holds it; "" for the world frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  //!< in that frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  //! Full extents along the shape's own axes. Sphere: its diameter on every axis. Capsule and
  //! cylinder: (diameter, diameter, length of the cylindrical part along z). Plane: (x, y, 0)
  //! extents.
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  std::array<float, 4> rgba = {0.7F, 0.7F, 0.7F, 1.0F};
};

}  // namespace hmd_sim
