#include "hmd_planner/planning/route_keeper.h"

#include <algorithm>
#include <stdexcept>

namespace hmd_planner {

RouteKeeper::RouteKeeper(const PlanResult& first_plan, Eigen::Vector2d goal, int lookahead)
    : route_(first_plan.dense), goal_(std::move(goal)), lookahead_(lookahead) {
  if (route_.rows() < 2) throw std::invalid_argument("route keeper: the first plan is empty");
  if (lookahead < 1) throw std::invalid_argument("replan_lookahead: expected >= 1");
}

RouteKeeper::Target RouteKeeper::targetAt(int t, const hmd_sim::SceneAdapter& scene) const {
  const int last = static_cast<int>(route_.rows()) - 1;
  // The last route state is the goal: aim at the goal itself rather than repeat it.
  for (int j = t + lookahead_; j < last; ++j) {
    const Eigen::VectorXd state = route_.row(j).transpose();
    if (scene.stateFits(state)) return {state, j - t};
  }
  return {goal_, std::max(last - t, lookahead_)};
}

}  // namespace hmd_planner
