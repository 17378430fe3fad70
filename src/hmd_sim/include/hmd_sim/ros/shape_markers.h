#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "hmd_sim/scene_shapes.h"

namespace hmd_sim {

//! rviz markers for scene shapes: each in its body's tf frame (`world_frame` for world shapes),
//! frame-locked so that it follows the body's transform without being republished. A capsule
//! becomes a cylinder and two spheres (rviz has no capsule); a plane a 1 mm thin box. Markers of
//! namespace `ns` are numbered from 0.
void appendShapeMarkers(const std::vector<SceneShape>& shapes, const std::string& world_frame,
                        const std::string& ns, visualization_msgs::MarkerArray& markers);

}  // namespace hmd_sim
