#pragma once

#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hmd_sim {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a);

//! A path (SceneAdapter::tracePath) as a LINE_STRIP in namespace `ns` with id `id`.
visualization_msgs::Marker pathMarker(const std::vector<Eigen::Vector3d>& points,
                                      const std::string& frame_id, const std::string& ns, int id,
                                      const std_msgs::ColorRGBA& colour);

}  // namespace hmd_sim
