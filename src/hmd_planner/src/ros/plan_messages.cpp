#include "hmd_planner/ros/plan_messages.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hmd_planner {
namespace {

std::vector<float> flatten(const Eigen::MatrixXd& m) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(static_cast<float>(m(r, c)));
  }
  return out;
}

std::vector<hmd_msgs::PlanLevel> levelMessages(const std::vector<PlanLevelResult>& levels) {
  std::vector<hmd_msgs::PlanLevel> out;
  for (const PlanLevelResult& level : levels) {
    hmd_msgs::PlanLevel l;
    l.level = static_cast<uint32_t>(level.level);
    l.stride = static_cast<uint32_t>(level.stride);
    l.length = static_cast<uint32_t>(level.states.rows());
    l.state_dim = static_cast<uint32_t>(level.states.cols());
    l.states = flatten(level.states);
    out.push_back(l);
  }
  return out;
}

// Distinct colours per level, from the dense level (orange) up to the coarsest (blue).
std_msgs::ColorRGBA levelColour(uint32_t level) {
  static const float kColours[][3] = {{1.0F, 0.55F, 0.0F}, {0.2F, 0.75F, 0.3F}, {0.2F, 0.45F, 1.0F},
                                      {0.7F, 0.3F, 0.9F},  {0.9F, 0.2F, 0.4F},  {0.4F, 0.8F, 0.9F}};
  const auto& c = kColours[(level - 1) % 6];
  std_msgs::ColorRGBA colour;
  colour.r = c[0];
  colour.g = c[1];
  colour.b = c[2];
  colour.a = 0.9F;
  return colour;
}

// A row-major N x D float array from a message as observations for the scene adapter.
Eigen::MatrixXd statesOf(const std::vector<float>& flat, uint32_t rows, uint32_t cols) {
  Eigen::MatrixXd states(rows, cols);
  for (uint32_t r = 0; r < rows; ++r) {
    for (uint32_t c = 0; c < cols; ++c) states(r, c) = flat[static_cast<size_t>(r) * cols + c];
  }
  return states;
}

// A row-major array the message says holds rows x cols values, checked first.
Eigen::MatrixXd checkedStates(const std::vector<float>& flat, uint32_t rows, uint32_t cols,
                              const std::string& where) {
  if (flat.size() != static_cast<size_t>(rows) * cols) {
    throw std::invalid_argument(where + ": expected " + std::to_string(rows) + " x " +
                                std::to_string(cols) + " values, got " +
                                std::to_string(flat.size()));
  }
  return statesOf(flat, rows, cols);
}

geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point point;
  point.x = p.x();
  point.y = p.y();
  point.z = p.z();
  return point;
}

}  // namespace

PlanResult fromPlanMessage(const hmd_msgs::Plan& plan, const std::string& where) {
  PlanResult result;
  for (size_t i = 0; i < plan.levels.size(); ++i) {
    const hmd_msgs::PlanLevel& level = plan.levels[i];
    const std::string field = where + ".levels[" + std::to_string(i) + "].states";
    result.levels.push_back({static_cast<int>(level.level), static_cast<int>(level.stride),
                             checkedStates(level.states, level.length, level.state_dim, field)});
  }
  result.dense =
      checkedStates(plan.dense_states, plan.dense_length, plan.state_dim, where + ".dense_states");
  if (plan.action_dim > 0) {
    if (plan.actions.size() % plan.action_dim != 0) {
      throw std::invalid_argument(where + ".actions: expected rows of " +
                                  std::to_string(plan.action_dim) + " values, got " +
                                  std::to_string(plan.actions.size()));
    }
    const auto rows = static_cast<uint32_t>(plan.actions.size() / plan.action_dim);
    result.actions = statesOf(plan.actions, rows, plan.action_dim);
  }
  result.start_level = plan.levels.empty() ? 1 : static_cast<int>(plan.levels.front().level);
  // Route keeping applies to planners that size their plans: HM-Diffuser's.
  result.sized = plan.planner == "hmd";
  result.seconds = plan.planning_time;
  return result;
}

hmd_msgs::Plan warmStartMessage(const WarmStart& warm) {
  hmd_msgs::Plan msg;
  msg.levels = levelMessages(warm.levels);
  msg.action_dim = static_cast<uint32_t>(warm.actions.cols());
  msg.actions = flatten(warm.actions);
  return msg;
}

hmd_msgs::Plan toPlanMessage(const PlanResult& plan, const Planner& planner,
                             const std::string& frame_id, const ros::Time& stamp) {
  hmd_msgs::Plan msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.scene = planner.scene().scene();
  msg.planner = planner.kind();
  msg.state_dim = static_cast<uint32_t>(planner.obsDim());
  msg.action_dim = static_cast<uint32_t>(planner.actionDim());
  msg.levels = levelMessages(plan.levels);
  msg.dense_length = static_cast<uint32_t>(plan.dense.rows());
  msg.dense_states = flatten(plan.dense);
  msg.actions = flatten(plan.actions);
  msg.planning_time = plan.seconds;
  return msg;
}

nav_msgs::Path toPath(const hmd_msgs::Plan& plan, const hmd_sim::SceneAdapter& scene,
                      const Eigen::Vector3d& origin) {
  nav_msgs::Path path;
  path.header = plan.header;
  const auto points =
      scene.planPoints(statesOf(plan.dense_states, plan.dense_length, plan.state_dim), 1, origin);
  for (const auto& p : points) {
    geometry_msgs::PoseStamped pose;
    pose.header = plan.header;
    pose.pose.position = toPoint(p);
    pose.pose.orientation.w = 1.0;
    path.poses.push_back(pose);
  }
  return path;
}

visualization_msgs::MarkerArray toLevelMarkers(const hmd_msgs::Plan& plan,
                                               const hmd_sim::SceneAdapter& scene,
                                               const Eigen::Vector3d& origin) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = plan.header.frame_id;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  uint32_t top = 1;
  for (const auto& level : plan.levels) top = std::max(top, level.level);
  for (const auto& level : plan.levels) {
    const double size = 0.04 + 0.04 * (level.level - 1);  // coarser levels larger
    const double lift = 0.05 * (level.level - 1);         // and drawn above finer ones
    const auto points = scene.planPoints(statesOf(level.states, level.length, level.state_dim),
                                         static_cast<int>(level.stride), origin);
    for (int kind :
         {visualization_msgs::Marker::LINE_STRIP, visualization_msgs::Marker::SPHERE_LIST}) {
      // The dense level has hundreds of states: its line says enough.
      if (kind == visualization_msgs::Marker::SPHERE_LIST && level.level == 1 && top > 1) continue;
      visualization_msgs::Marker m;
      m.header.frame_id = plan.header.frame_id;  // stamp 0: draw with the latest transform
      m.ns = "level_" + std::to_string(level.level);
      m.id = kind == visualization_msgs::Marker::LINE_STRIP ? 0 : 1;
      m.type = kind;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = kind == visualization_msgs::Marker::LINE_STRIP ? size * 0.5 : size * 2.0;
      m.scale.y = m.scale.z = size * 2.0;
      m.color = levelColour(level.level);
      for (const auto& p : points) m.points.push_back(toPoint(p + Eigen::Vector3d(0, 0, lift)));
      array.markers.push_back(m);
    }
  }
  return array;
}

}  // namespace hmd_planner
