#pragma once

#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>

#include <string>

#include "hmd_sim/maze_layout.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a);
//! Every wall cell as one CUBE_LIST (namespace "walls"), in the suite's cell convention.
visualization_msgs::Marker wallMarker(const MazeLayout& layout, const std::string& frame_id);
//! A trajectory's positions as a LINE_STRIP in namespace `ns` with id `id`.
visualization_msgs::Marker trajectoryMarker(const TrajectoryRecord& record,
                                            const std::string& frame_id, const std::string& ns,
                                            int id, const std_msgs::ColorRGBA& colour);

}  // namespace hmd_sim
