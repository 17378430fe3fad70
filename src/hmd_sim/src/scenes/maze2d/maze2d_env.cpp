#include "hmd_sim/scenes/maze2d/maze2d_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

namespace hmd_sim {
namespace {

std::string formatXy(const Eigen::Vector2d& xy) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.3f, %.3f)", xy.x(), xy.y());
  return text;
}

struct WallBox {
  int row0, row1, col0, col1;  // inclusive cell ranges
};

// Horizontal runs of wall cells, merged downwards while the run below spans the same columns.
std::vector<WallBox> mergeWalls(const MazeLayout& layout) {
  std::vector<WallBox> boxes;
  std::vector<std::vector<bool>> used(static_cast<size_t>(layout.rows()),
                                      std::vector<bool>(static_cast<size_t>(layout.cols())));
  auto isFreeWall = [&](int r, int c) {
    return layout.isWall({r, c}) && !used[static_cast<size_t>(r)][static_cast<size_t>(c)];
  };
  for (int r = 0; r < layout.rows(); ++r) {
    for (int c = 0; c < layout.cols(); ++c) {
      if (!isFreeWall(r, c)) continue;
      int c1 = c;
      while (c1 + 1 < layout.cols() && isFreeWall(r, c1 + 1)) ++c1;
      int r1 = r;
      auto rowMatches = [&](int row) {
        for (int k = c; k <= c1; ++k) {
          if (!isFreeWall(row, k)) return false;
        }
        const bool left_open = c == 0 || !isFreeWall(row, c - 1);
        const bool right_open = c1 + 1 >= layout.cols() || !isFreeWall(row, c1 + 1);
        return left_open && right_open;
      };
      while (r1 + 1 < layout.rows() && rowMatches(r1 + 1)) ++r1;
      for (int rr = r; rr <= r1; ++rr) {
        for (int k = c; k <= c1; ++k) used[static_cast<size_t>(rr)][static_cast<size_t>(k)] = true;
      }
      boxes.push_back({r, r1, c, c1});
    }
  }
  return boxes;
}

}  // namespace

std::string buildMaze2dMjcf(const Maze2dSpec& spec) {
  using P = Maze2dPhysics;
  std::ostringstream xml;
  xml << "<mujoco model=\"" << spec.name << "\">\n"
      << "  <compiler inertiafromgeom=\"true\" angle=\"radian\" coordinate=\"local\""
         " autolimits=\"true\"/>\n"
      << "  <option timestep=\"" << P::kTimestep
      << "\" gravity=\"0 0 0\" iterations=\"20\" integrator=\"Euler\"/>\n"
      << "  <default>\n"
      << "    <joint damping=\"" << P::kDamping << "\" limited=\"false\"/>\n"
      << "    <geom friction=\".5 .1 .1\" density=\"" << P::kDensity
      << "\" margin=\"0.002\" condim=\"1\" contype=\"2\" conaffinity=\"1\"/>\n"
      << "  </default>\n"
      << "  <worldbody>\n"
      // The floor is drawn but never collides: the point mass has no z freedom.
      << "    <geom name=\"ground\" type=\"plane\" size=\"40 40 0.25\" pos=\"0 0 -0.1\""
         " contype=\"0\" conaffinity=\"0\" rgba=\"0.9 0.9 0.9 1\"/>\n"
      << "    <body name=\"particle\" pos=\"0 0 0\">\n"
      << "      <geom name=\"particle_geom\" type=\"sphere\" size=\"" << P::kRadius
      << "\" contype=\"1\" conaffinity=\"1\" rgba=\"0.2 0.6 1 1\"/>\n"
      << "      <joint name=\"ball_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
      << "      <joint name=\"ball_y\" type=\"slide\" axis=\"0 1 0\"/>\n"
      << "    </body>\n";
  int index = 0;
  for (const WallBox& box : mergeWalls(spec.layout)) {
    const double cx = 0.5 * (box.row0 + box.row1);
    const double cy = 0.5 * (box.col0 + box.col1);
    const double hx = 0.5 * (box.row1 - box.row0 + 1);
    const double hy = 0.5 * (box.col1 - box.col0 + 1);
    xml << "    <geom name=\"wall_" << index++ << "\" type=\"box\" pos=\"" << cx << " " << cy
        << " 0\" size=\"" << hx << " " << hy << " " << P::kWallHalfHeight
        << "\" rgba=\"0.4 0.4 0.45 1\"/>\n";
  }
  xml << "  </worldbody>\n"
      << "  <actuator>\n"
      << "    <motor joint=\"ball_x\" gear=\"" << P::kGear << "\" ctrlrange=\"-1 1\"/>\n"
      << "    <motor joint=\"ball_y\" gear=\"" << P::kGear << "\" ctrlrange=\"-1 1\"/>\n"
      << "  </actuator>\n"
      << "</mujoco>\n";
  return xml.str();
}

Maze2dEnv::Maze2dEnv(const std::string& scene) : Maze2dEnv(loadMaze2dSpec(scene)) {}

Maze2dEnv::Maze2dEnv(Maze2dSpec spec)
    : MujocoEnv(loadModelFromXml(buildMaze2dMjcf(spec)), /*frame_skip=*/1), spec_(std::move(spec)) {
  goal_ = cellCenter(spec_.layout.goalCell());
  reset(ResetRequest{});
}

Bounds Maze2dEnv::observationBounds() const {
  const Eigen::Vector2d lo = spec_.layout.lowerBound();
  const Eigen::Vector2d hi = spec_.layout.upperBound();
  using P = Maze2dPhysics;
  return {Eigen::Vector4d(lo.x(), lo.y(), -P::kMaxSpeed, -P::kMaxSpeed),
          Eigen::Vector4d(hi.x(), hi.y(), P::kMaxSpeed, P::kMaxSpeed)};
}

Bounds Maze2dEnv::actionBounds() const {
  return {Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.0)};
}

bool fitsAt(const MazeLayout& layout, const Eigen::Vector2d& xy) {
  const Cell cell = cellAt(xy.x(), xy.y());
  return layout.contains(cell) && layout.isFree(cell) &&
         layout.clearance(xy) >= Maze2dPhysics::kRadius - Maze2dPhysics::kMaxContactPenetration;
}

void setSparseGoalRewards(TrajectoryRecord& record, const Eigen::Vector2d& goal) {
  record.goal = {static_cast<float>(goal.x()), static_cast<float>(goal.y())};
  const int length = static_cast<int>(record.observations.size()) / record.obs_dim;
  record.rewards.resize(static_cast<size_t>(length));
  for (int t = 0; t < length; ++t) {
    const float* s = record.observationAt(t);
    const double dist = std::hypot(s[0] - goal.x(), s[1] - goal.y());
    record.rewards[static_cast<size_t>(t)] = dist <= Maze2dPhysics::kGoalRadius ? 1.0F : 0.0F;
  }
}

void requireFreePosition(const MazeLayout& layout, const Eigen::Vector2d& xy,
                         const std::string& field) {
  const Cell cell = cellAt(xy.x(), xy.y());
  if (!layout.contains(cell)) {
    throw std::invalid_argument(field + " " + formatXy(xy) + " is off the map: cell " +
                                toString(cell) + " is outside the " +
                                std::to_string(layout.rows()) + "x" +
                                std::to_string(layout.cols()) + " grid");
  }
  if (layout.isWall(cell)) {
    throw std::invalid_argument(field + " " + formatXy(xy) + " lies in wall cell " +
                                toString(cell));
  }
  if (layout.clearance(xy) < Maze2dPhysics::kRadius - Maze2dPhysics::kMaxContactPenetration) {
    throw std::invalid_argument(field + " " + formatXy(xy) + " in cell " + toString(cell) +
                                " overlaps a neighbouring wall (agent radius " +
                                std::to_string(Maze2dPhysics::kRadius) + ")");
  }
}

void Maze2dEnv::resetScene(const ResetRequest& request) {
  std::mt19937_64 rng(request.seed);
  Eigen::Vector4d start = Eigen::Vector4d::Zero();
  if (request.start) {
    const Eigen::VectorXd& s = *request.start;
    if (s.size() != 2 && s.size() != 4) {
      throw std::invalid_argument("start: expected 2 (x, y) or 4 (x, y, vx, vy) values, got " +
                                  std::to_string(s.size()));
    }
    requireFiniteVector(s, static_cast<int>(s.size()), "start");
    requireFreePosition(s.head<2>(), "start");
    start.head(s.size()) = s;
  } else {
    const auto& cells = spec_.layout.freeCells();
    std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    std::normal_distribution<double> speed(0.0, 0.1);
    const Eigen::Vector2d centre = cellCenter(cells[pick(rng)]);
    start << centre.x() + jitter(rng), centre.y() + jitter(rng), speed(rng), speed(rng);
  }
  Eigen::Vector2d goal = cellCenter(spec_.layout.goalCell());
  if (request.goal) {
    requireFiniteVector(*request.goal, 2, "goal");
    requireFreePosition(*request.goal, "goal");
    goal = *request.goal;
  }
  mj_resetData(model(), mutableData());
  goal_ = goal;
  writeState(start);
}

double Maze2dEnv::advance(const Eigen::VectorXd& action) {
  using P = Maze2dPhysics;
  mjData* data = mutableData();
  for (int i = 0; i < 2; ++i) {
    data->ctrl[i] = std::clamp(action[i], -1.0, 1.0);
    data->qvel[i] = std::clamp(data->qvel[i], -P::kMaxSpeed, P::kMaxSpeed);
  }
  simulate();
  return goalReward();
}

Eigen::VectorXd Maze2dEnv::observation() const {
  const mjData* d = data();
  return Eigen::Vector4d(d->qpos[0], d->qpos[1], d->qvel[0], d->qvel[1]);
}

std::vector<SceneShape> Maze2dEnv::goalShapes() const {
  SceneShape disc;
  disc.kind = SceneShape::Kind::kCylinder;
  disc.name = "goal";
  disc.position = Eigen::Vector3d(goal_.x(), goal_.y(), 0.0);
  disc.extents =
      Eigen::Vector3d(2.0 * Maze2dPhysics::kGoalRadius, 2.0 * Maze2dPhysics::kGoalRadius, 0.02);
  disc.rgba = {0.1F, 0.8F, 0.2F, 0.6F};
  return {disc};
}

double Maze2dEnv::goalReward() const {
  const Eigen::Vector2d xy(data()->qpos[0], data()->qpos[1]);
  return (xy - goal_).norm() <= Maze2dPhysics::kGoalRadius ? 1.0 : 0.0;
}

void Maze2dEnv::writeState(const Eigen::VectorXd& state) {
  requireFiniteVector(state, stateDim(), "state");
  requireFreePosition(state.head<2>(), "state");
  mjData* d = mutableData();
  d->qpos[0] = state[0];
  d->qpos[1] = state[1];
  d->qvel[0] = state[2];
  d->qvel[1] = state[3];
  d->ctrl[0] = d->ctrl[1] = 0.0;
  mj_forward(model(), d);
}

}  // namespace hmd_sim
