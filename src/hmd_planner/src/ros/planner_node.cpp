#include "hmd_planner/ros/planner_node.h"

#include <hmd_msgs/Plan.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <limits>

#include "hmd_planner/ros/plan_messages.h"

namespace hmd_planner {

PlannerNode::PlannerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {}

bool PlannerNode::init() {
  std::string model_dir;
  if (!pnh_.getParam("model_dir", model_dir) || model_dir.empty()) {
    ROS_FATAL(
        "planner_node: parameter ~model_dir (a planner directory with planner.yaml) is "
        "required");
    return false;
  }
  int threads = 2;
  pnh_.param("threads", threads, 2);
  pnh_.param<std::string>("frame_id", frame_id_, "world");
  pnh_.param<std::string>("sampler", sampler_, "");
  pnh_.param("steps", steps_, 0);
  pnh_.param("eta", eta_, -1.0);
  pnh_.param("candidates", candidates_, 0);
  if (threads < 1 || steps_ < 0 || candidates_ < 0) {
    ROS_FATAL("planner_node: ~threads must be >= 1, ~steps and ~candidates >= 0");
    return false;
  }
  if (!(eta_ <= 1.0)) {
    ROS_FATAL("planner_node: ~eta must be negative (the model's planner.yaml) or in [0, 1]");
    return false;
  }
  torch::set_num_threads(threads);
  try {
    planner_ = loadPlanner(model_dir);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("planner_node: cannot load the planner: " << e.what());
    return false;
  }
  plan_pub_ = nh_.advertise<hmd_msgs::Plan>("plan", 1, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>("plan_path", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("plan_levels", 1, true);
  if (!planner_->scene().planAnchorBody().empty()) {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  }
  service_ = nh_.advertiseService("get_plan", &PlannerNode::onGetPlan, this);
  ROS_INFO_STREAM("planner_node: " << planner_->kind() << " planner for "
                                   << planner_->scene().scene() << " (" << planner_->levels()
                                   << " levels) from " << model_dir);
  return true;
}

bool PlannerNode::onGetPlan(hmd_msgs::GetPlan::Request& req, hmd_msgs::GetPlan::Response& res) {
  PlanRequest request;
  request.start = Eigen::Map<const Eigen::VectorXf>(req.start.data(),
                                                    static_cast<Eigen::Index>(req.start.size()))
                      .cast<double>();
  request.goal =
      Eigen::Map<const Eigen::VectorXf>(req.goal.data(), static_cast<Eigen::Index>(req.goal.size()))
          .cast<double>();
  request.level = req.level == 0 ? -1 : req.level;
  request.seed = req.seed;
  request.objective = req.objective;
  request.sampler = req.sampler.empty() ? sampler_ : req.sampler;
  request.steps = req.steps > 0 ? static_cast<int>(req.steps) : steps_;
  request.eta = eta_;
  request.candidates = candidates_;
  // uint32 on the wire: a budget beyond int range means the same as the full top window.
  request.budget_steps =
      static_cast<int>(std::min<uint32_t>(req.budget_steps, std::numeric_limits<int>::max()));
  request.first_segment_only = req.first_segment_only;
  const Eigen::Vector3d origin = anchorPosition();
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    if (req.warm_start_noise != 0.0F) {
      const PlanResult previous = fromPlanMessage(req.warm_start_plan, "warm_start_plan");
      request.warm_start = {previous.levels, previous.actions,
                            static_cast<int>(std::min<uint32_t>(req.warm_start_steps_executed,
                                                                std::numeric_limits<int>::max())),
                            req.warm_start_noise};
    }
    const PlanResult plan = planner_->plan(request);
    res.plan = toPlanMessage(plan, *planner_, frame_id_, ros::Time::now());
    res.success = true;
    char summary[160];
    std::snprintf(summary, sizeof(summary),
                  "%s plan from level %d: %zu levels, %ld dense states, feasibility %.2f, %.3f s",
                  planner_->kind().c_str(), plan.start_level, plan.levels.size(),
                  static_cast<long>(plan.dense.rows()), plan.feasibility, plan.seconds);
    res.message = summary;
    plan_pub_.publish(res.plan);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    ROS_WARN_STREAM("get_plan refused: " << e.what());
    return true;
  }
  // Pictures of a plan that was served: a failure to draw it is not the request's.
  try {
    path_pub_.publish(toPath(res.plan, planner_->scene(), origin));
    markers_pub_.publish(toLevelMarkers(res.plan, planner_->scene(), origin));
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(10.0, "planner_node: cannot draw the plan: " << e.what());
  }
  return true;
}

Eigen::Vector3d PlannerNode::anchorPosition() {
  const std::string body = planner_->scene().planAnchorBody();
  if (body.empty()) return Eigen::Vector3d::Zero();
  try {
    const auto t = tf_buffer_.lookupTransform(frame_id_, body, ros::Time(0)).transform.translation;
    return Eigen::Vector3d(t.x, t.y, t.z);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_STREAM_THROTTLE(10.0, "planner_node: no tf of '" << body << "' in '" << frame_id_
                                                              << "' (" << e.what()
                                                              << "): plans drawn from the origin");
    return Eigen::Vector3d::Zero();
  }
}

}  // namespace hmd_planner
