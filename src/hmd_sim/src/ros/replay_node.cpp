#include "hmd_sim/ros/replay_node.h"

#include <stdexcept>

#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/ros/path_markers.h"
#include "hmd_sim/ros/shape_markers.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_sim {

ReplayNode::ReplayNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool ReplayNode::init() {
  frame_id_ = pnh_.param<std::string>("frame_id", "world");
  keep_ = pnh_.param("keep", 20);
  if (keep_ < 1 || keep_ > 10000) {
    ROS_ERROR_STREAM("replay_node: parameter ~keep is " << keep_ << ", expected in [1, 10000]");
    return false;
  }
  scene_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("replay/scene", 1, true);
  trajectories_pub_ =
      nh_.advertise<visualization_msgs::MarkerArray>("replay/trajectories", 1, true);
  trajectory_sub_ = nh_.subscribe(kTrajectoryTopic, 100, &ReplayNode::onTrajectory, this);
  return true;
}

void ReplayNode::onTrajectory(const hmd_msgs::Trajectory::ConstPtr& message) {
  TrajectoryRecord record;
  std::vector<Eigen::Vector3d> path;
  try {
    record = fromMessage(*message);
    validateRecord(record, "trajectory " + std::to_string(message->id));
    if (!scene_) {
      auto scene = makeSceneAdapter(record.scene);
      path = scene->tracePath(record);
      // Only the world's own geoms: bodies move, and nothing publishes their frames here.
      std::vector<SceneShape> world;
      for (const SceneShape& shape : scene->makeEnv()->geomShapes()) {
        if (shape.body.empty()) world.push_back(shape);
      }
      visualization_msgs::MarkerArray markers;
      appendShapeMarkers(world, frame_id_, "scene", markers);
      scene_pub_.publish(markers);
      scene_ = std::move(scene);
    } else if (record.scene != scene_->scene()) {
      throw std::invalid_argument("scene '" + record.scene + "' differs from the replay's '" +
                                  scene_->scene() + "'");
    } else {
      path = scene_->tracePath(record);
    }
  } catch (const std::exception& e) {
    ++refused_;
    ROS_WARN_STREAM("replay_node: refused trajectory " << message->id << ": " << e.what());
    return;
  }
  // Round 0 (base / standard) blue, PTE rounds shade towards orange.
  const float heat = std::min(1.0F, static_cast<float>(record.round) / 5.0F);
  shown_.push_back(pathMarker(path, frame_id_, "trajectories", next_id_++ % keep_,
                              rgba(0.2F + 0.8F * heat, 0.5F, 1.0F - 0.8F * heat, 0.9F)));
  if (static_cast<int>(shown_.size()) > keep_) shown_.pop_front();
  visualization_msgs::MarkerArray markers;
  markers.markers.assign(shown_.begin(), shown_.end());
  trajectories_pub_.publish(markers);
}

}  // namespace hmd_sim
