#include "hmd_sim/scenes/kitchen/kitchen_demonstrator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace hmd_sim {
namespace {

constexpr int kArmJoints = 7;
// The finger pads' centre lies this far behind the end-effector site along the hand's z axis.
constexpr double kPadBehindSite = 0.0186;
constexpr double kOpen = 0.04;
constexpr double kClosed = 0.0;
// Damping of the least-squares inverse (m, rad): keeps joint speeds bounded near singularities.
constexpr double kDamping = 0.05;
// Share of the remaining pose error the IK asks to remove per control step.
constexpr double kErrorGain = 1.5;
// Largest position (m) and rotation (rad) error one step aims at.
constexpr double kMaxStepPosition = 0.1;
constexpr double kMaxStepRotation = 0.25;
// The posture the null space is pulled toward: the start pose's arm joints.
constexpr double kPostureGain = 0.03;
// A joint this close to a limit (rad) counts as at it.
constexpr double kLimitMargin = 0.03;
// How close (m) the hand must be to a pose just before a contact before it goes on.
constexpr double kSettleTolerance = 0.008;

// A hand orientation whose approach axis (z) is `approach` and whose fingers open across
// `across` (made orthogonal to z). Of the two mirror grasps it picks the one that leaves the
// wrist (joint 7, which turns the hand about its z axis) farther from its limits, predicting the
// wrist angle from the twist about z between the current and the candidate orientation.
Eigen::Quaterniond handFacing(const Eigen::Vector3d& approach, const Eigen::Vector3d& across,
                              const Eigen::Quaterniond& current, double wrist, double wrist_low,
                              double wrist_high) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d y0 = (across - across.dot(z) * z).normalized();
  // Every candidate keeping kWristClearance from both limits is acceptable; among those the
  // smaller turn wins, otherwise the larger clearance.
  constexpr double kWristClearance = 0.6;
  Eigen::Quaterniond best;
  double best_score = -1e9;
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector3d y = sign * y0;
    Eigen::Matrix3d rotation;
    rotation.col(0) = y.cross(z);
    rotation.col(1) = y;
    rotation.col(2) = z;
    const Eigen::Quaterniond candidate(rotation);
    const Eigen::Quaterniond relative = current.inverse() * candidate;
    const double twist = 2.0 * std::atan2(relative.z(), relative.w());
    const double predicted = wrist + std::remainder(twist, 2.0 * M_PI);
    const double margin = std::min(predicted - wrist_low, wrist_high - predicted);
    const double score =
        std::min(margin, kWristClearance) * 10.0 - candidate.angularDistance(current);
    if (score > best_score) {
      best_score = score;
      best = candidate;
    }
  }
  return best;
}

Eigen::Quaterniond aboutAxis(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// Waypoints along a hinge's arc: the grasp point and the hand turn with the door about `axis`
// through `pivot`, from the current angle `from` to `to`.
void appendArc(std::vector<HandWaypoint>& waypoints, const HandWaypoint& grasp,
               const Eigen::Vector3d& pivot, const Eigen::Vector3d& axis, double from, double to,
               double seconds, int pieces) {
  for (int k = 1; k <= pieces; ++k) {
    const double turn = (to - from) * k / pieces;
    const Eigen::Quaterniond rotation = aboutAxis(axis, turn);
    HandWaypoint w = grasp;
    w.position = pivot + rotation * (grasp.position - pivot);
    w.orientation = rotation * grasp.orientation;
    w.duration = seconds / pieces;
    waypoints.push_back(w);
  }
}

}  // namespace

std::vector<std::string> KitchenDemonstrator::subtasks() {
  return {"microwave",     "kettle",        "light_switch", "slide_cabinet",
          "hinge_cabinet", "bottom_burner", "top_burner"};
}

KitchenDemonstrator::KitchenDemonstrator(KitchenEnv& env, KitchenDemoStyle style, uint64_t seed)
    : env_(env), style_(style), rng_(seed) {
  if (!(style_.speed_min > 0.0) || style_.speed_max < style_.speed_min) {
    throw std::invalid_argument("style: expected 0 < speed_min <= speed_max");
  }
  site_ = mj_name2id(env_.model(), mjOBJ_SITE, "end_effector");
  if (site_ < 0) {
    throw std::invalid_argument(env_.spec().model_file + ": no site 'end_effector' on the hand");
  }
}

Eigen::Vector3d KitchenDemonstrator::handPosition() const {
  const mjtNum* p = env_.data()->site_xpos + 3 * static_cast<ptrdiff_t>(site_);
  return {p[0], p[1], p[2]};
}

Eigen::Quaterniond KitchenDemonstrator::handOrientation() const {
  const mjtNum* m = env_.data()->site_xmat + 9 * static_cast<ptrdiff_t>(site_);
  Eigen::Matrix3d rotation;
  rotation << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return Eigen::Quaterniond(rotation);
}

Eigen::Vector3d KitchenDemonstrator::geomPosition(const char* geom) const {
  const int id = mj_name2id(env_.model(), mjOBJ_GEOM, geom);
  if (id < 0) throw std::invalid_argument(env_.spec().model_file + ": no geom '" + geom + "'");
  const mjtNum* p = env_.data()->geom_xpos + 3 * static_cast<ptrdiff_t>(id);
  return {p[0], p[1], p[2]};
}

Eigen::Vector3d KitchenDemonstrator::jitter() {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return style_.waypoint_jitter * Eigen::Vector3d(unit(rng_), unit(rng_), unit(rng_));
}

Eigen::VectorXd KitchenDemonstrator::actionToward(const HandWaypoint& target) const {
  const mjModel* m = env_.model();
  const mjData* d = env_.data();
  const double dt = env_.dt();
  const double scale = env_.spec().action_scale;

  Eigen::Vector3d position_error = target.position - handPosition();
  if (position_error.norm() > kMaxStepPosition) {
    position_error *= kMaxStepPosition / position_error.norm();
  }
  const Eigen::AngleAxisd turn(target.orientation * handOrientation().inverse());
  Eigen::Vector3d rotation_error = turn.axis() * turn.angle();
  if (turn.angle() > kMaxStepRotation) rotation_error *= kMaxStepRotation / turn.angle();
  Eigen::Matrix<double, 6, 1> twist;
  twist << position_error, rotation_error;
  twist *= kErrorGain / dt;

  std::vector<mjtNum> jacp(3 * static_cast<size_t>(m->nv)), jacr(3 * static_cast<size_t>(m->nv));
  mj_jacSite(m, d, jacp.data(), jacr.data(), site_);
  Eigen::Matrix<double, 6, kArmJoints> jacobian;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < kArmJoints; ++c) {
      jacobian(r, c) = jacp[r * m->nv + c];
      jacobian(r + 3, c) = jacr[r * m->nv + c];
    }
  }
  // Damped least squares; a joint at its limit that the solution would push further drops out
  // of the Jacobian and the rest re-solve (MuJoCo's limits would stop it anyway, so the other
  // joints must make up that motion).
  Eigen::Matrix<double, kArmJoints, 1> posture;
  for (int j = 0; j < kArmJoints; ++j) {
    const int joint = m->dof_jntid[j];
    const double low = m->jnt_range[2 * static_cast<ptrdiff_t>(joint)] + kLimitMargin;
    const double high = m->jnt_range[2 * static_cast<ptrdiff_t>(joint) + 1] - kLimitMargin;
    const double rest = std::clamp(env_.spec().init_qpos[j], low, high);
    posture[j] = kPostureGain * (rest - d->qpos[j]) / dt;
  }
  Eigen::Matrix<double, kArmJoints, 1> joint_velocity;
  std::array<bool, kArmJoints> locked{};
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::Matrix<double, 6, kArmJoints> active = jacobian;
    for (int j = 0; j < kArmJoints; ++j) {
      if (locked[j]) active.col(j).setZero();
    }
    const Eigen::Matrix<double, 6, 6> gram =
        active * active.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, kArmJoints, 6> pseudo_inverse =
        active.transpose() * gram.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
    Eigen::Matrix<double, kArmJoints, 1> null_motion =
        (Eigen::Matrix<double, kArmJoints, kArmJoints>::Identity() - pseudo_inverse * active) *
        posture;
    joint_velocity = pseudo_inverse * twist + null_motion;
    bool changed = false;
    for (int j = 0; j < kArmJoints; ++j) {
      if (locked[j]) {
        joint_velocity[j] = 0.0;
        continue;
      }
      const int joint = m->dof_jntid[j];
      const bool at_low =
          d->qpos[j] < m->jnt_range[2 * static_cast<ptrdiff_t>(joint)] + kLimitMargin;
      const bool at_high =
          d->qpos[j] > m->jnt_range[2 * static_cast<ptrdiff_t>(joint) + 1] - kLimitMargin;
      if ((at_low && joint_velocity[j] < 0.0) || (at_high && joint_velocity[j] > 0.0)) {
        locked[j] = true;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int j = 0; j < kArmJoints; ++j) {
    if (locked[j]) joint_velocity[j] = 0.0;
  }

  Eigen::VectorXd action(env_.actionDim());
  for (int j = 0; j < kArmJoints; ++j) action[j] = joint_velocity[j] / scale;
  for (int f = kArmJoints; f < env_.actionDim(); ++f) {
    action[f] = (target.fingers - d->qpos[f]) / (dt * scale);
  }
  // Scale the arm's velocities together so the hand keeps its direction when one saturates.
  const double largest = action.head(kArmJoints).cwiseAbs().maxCoeff();
  if (largest > 1.0) action.head(kArmJoints) /= largest;
  return action.cwiseMax(-1.0).cwiseMin(1.0);
}

std::vector<HandWaypoint> KitchenDemonstrator::program(const std::string& subtask) {
  const mjData* d = env_.data();
  const Eigen::Quaterniond now = handOrientation();
  const int wrist_joint = env_.model()->dof_jntid[kArmJoints - 1];
  const auto facing = [&](const Eigen::Vector3d& approach, const Eigen::Vector3d& across) {
    return handFacing(approach, across, now, d->qpos[kArmJoints - 1],
                      env_.model()->jnt_range[2 * static_cast<ptrdiff_t>(wrist_joint)],
                      env_.model()->jnt_range[2 * static_cast<ptrdiff_t>(wrist_joint) + 1]);
  };
  const Eigen::Vector3d up(0, 0, 1);
  const auto speed = [&](double seconds) { return seconds / speed_; };
  std::vector<HandWaypoint> w;
  // Every program starts from a clear pose in front of the kitchen, so the arm never sweeps
  // through the objects between subtasks; its orientation is the program's first.
  const auto transit = [&](const Eigen::Quaterniond& q) {
    const Eigen::Vector3d clear = Eigen::Vector3d(-0.3, 0.22, 2.15) + 4.0 * jitter();
    w.insert(w.begin(), HandWaypoint{clear, q, kOpen, speed(1.2), 0.0});
  };

  // Grasp a vertical handle from the front: approach `into` the handle, pads on its centre.
  const auto grasp_vertical = [&](const Eigen::Vector3d& handle, const Eigen::Vector3d& into) {
    const Eigen::Quaterniond q = facing(into, up.cross(into));
    const Eigen::Vector3d site = handle + kPadBehindSite * into.normalized();
    constexpr double settle = 0.6;  // s: the servos lag, so the hand waits before closing
    w.push_back({site - 0.12 * into.normalized() + jitter(), q, kOpen, speed(1.6), settle,
                 kSettleTolerance});
    w.push_back({site, q, kOpen, speed(0.8), settle, kSettleTolerance});
    w.push_back({site, q, kClosed, speed(0.6), 0.3});
    return w.back();
  };
  const auto release_and_back = [&](const Eigen::Vector3d& back) {
    HandWaypoint last = w.back();
    last.fingers = kOpen;
    last.duration = speed(0.4);
    w.push_back(last);
    last.position += back;
    last.duration = speed(0.8);
    w.push_back(last);
  };
  const auto hinge_anchor = [&](const char* joint) {
    const int j = mj_name2id(env_.model(), mjOBJ_JOINT, joint);
    const mjtNum* a = d->xanchor + 3 * static_cast<ptrdiff_t>(j);
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };

  if (subtask == "microwave" || subtask == "hinge_cabinet") {
    // Grasp the handle and carry it along the door's arc, the hand turning with the door. The
    // hand approaches turned from the door's normal toward the opening direction, so the far
    // pad's face hooks behind the handle instead of holding it by friction alone.
    const bool microwave = subtask == "microwave";
    const double angle = d->qpos[microwave ? 22 : 21];
    const double opening = microwave ? -1.0 : 1.0;
    constexpr double hook = 0.4;                    // rad
    const double door_yaw = microwave ? 0.3 : 0.0;  // the microwave stands yawed
    const auto into_at = [&](double door_angle) {
      const double yaw = door_yaw + door_angle + opening * hook;
      return Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    };
    const Eigen::Vector3d handle = geomPosition(microwave ? "micro_handle" : "rightdoor_handle");
    if (microwave) {
      // Pass left of the kettle, in front of the microwave, before reaching in.
      const Eigen::Vector3d into = into_at(angle);
      w.push_back({Eigen::Vector3d(handle.x() + 0.02, 0.12, 1.95) + jitter(),
                   facing(into, up.cross(into)), kOpen, speed(1.4), 0.0});
    }
    grasp_vertical(handle, into_at(angle));
    const Eigen::Vector3d pivot = hinge_anchor(microwave ? "microjoint" : "rightdoorhinge");
    const double goal = microwave ? -0.9 : 1.35;
    appendArc(w, w.back(), pivot, up, angle, goal, speed(microwave ? 2.4 : 3.2), 8);
    w.back().hold = 0.2;
    release_and_back(-0.12 * into_at(goal));
  } else if (subtask == "slide_cabinet") {
    const Eigen::Vector3d into(0, 1, 0);
    HandWaypoint slide = grasp_vertical(geomPosition("slide_handle"), into);
    slide.position.x() += 0.42 - d->qpos[19];
    slide.duration = speed(2.0);
    w.push_back(slide);
    release_and_back(-0.12 * into);
  } else if (subtask == "light_switch") {
    // Push the lever's free end toward -x with the closed fingers.
    const Eigen::Vector3d lever = geomPosition("lightswitch_lever");
    const Eigen::Vector3d into(0, 1, 0);
    const Eigen::Quaterniond q = facing(into, up.cross(into));
    const Eigen::Vector3d side(lever.x() + 0.065, lever.y() + kPadBehindSite, lever.z());
    w.push_back({side - 0.12 * into + jitter(), q, kClosed, speed(1.6), 0.3, kSettleTolerance});
    w.push_back({side, q, kClosed, speed(0.8), 0.3, kSettleTolerance});
    HandWaypoint push{side, q, kClosed, speed(1.4), 0.2};
    push.position.x() = lever.x() - 0.11;
    w.push_back(push);
    HandWaypoint back = push;
    back.position -= 0.12 * into;
    back.duration = speed(0.8);
    w.push_back(back);
  } else if (subtask == "bottom_burner" || subtask == "top_burner") {
    // Push one end of the knob's bar sideways with the closed fingers and swing them about the
    // knob's axis (world -y); turning a knob negative moves its bar's top toward +x and its
    // bottom toward -x. The bottom-left knob (bottom burner) sits below the top-left one with a
    // 2 cm gap between their bars, so each is pushed at its free end: the bottom knob's bottom
    // from the right, the top knob's top from the left. Closed fingers rest on their joint
    // limits, so the push does not depend on the finger servos.
    const bool bottom = subtask == "bottom_burner";
    const Eigen::Vector3d grip = geomPosition(bottom ? "knob2_grip" : "knob4_grip");
    const double angle = d->qpos[bottom ? 11 : 15];
    // D4RL: -0.88 (bottom), -0.92 (top); the top knob's bar slips from the block as it turns, so
    // its swing goes further.
    const double goal = bottom ? -0.95 : -1.25;
    const Eigen::Vector3d into(0, 1, 0);
    // The bottom knob is pushed with the fingers opening along x (the finger block 4 cm wide,
    // 2 cm tall, the hand's wide side level and below the light switch's lever); the top knob
    // with the fingers opening vertically (the block 2 cm wide, the hand upright), since the
    // level hand would need the wrist past its limit there. Fingertips 8 mm short of the knob's
    // disc, the block 9 mm beside the bar (the hand tracks to a few mm), 3 cm from the axis.
    // The bottom knob's pose, to the right of its bar, is past the wrist's (joint 6) limit with
    // the hand facing straight in; turned 0.3 rad to the right it is within reach.
    const double yaw = bottom ? 0.3 : 0.0;
    const Eigen::Vector3d approach(std::sin(yaw), std::cos(yaw), 0.0);
    const Eigen::Quaterniond q = facing(approach, bottom ? up.cross(into) : up);
    const double half_block = bottom ? 0.02 : 0.01;
    const double side = bottom ? 1.0 : -1.0;
    const Eigen::Vector3d site(grip.x() + side * (0.014 + 0.009 + half_block),
                               grip.y() - 0.021 + kPadBehindSite, grip.z() - side * 0.03);
    w.push_back({site - 0.12 * into + jitter(), q, kClosed, speed(1.6), 0.3, kSettleTolerance});
    w.push_back({site, q, kClosed, speed(0.8), 0.3, kSettleTolerance});
    appendArc(w, w.back(), grip, Eigen::Vector3d(0, -1, 0), angle, goal, speed(2.4), 6);
    w.back().hold = 0.2;
    HandWaypoint back = w.back();
    back.position -= 0.12 * into;
    back.duration = speed(0.8);
    w.push_back(back);
  } else if (subtask == "kettle") {
    // From above: the fingers close across the handle, which runs along x.
    const Eigen::Vector3d handle = geomPosition("kettle_handle");
    const Eigen::Vector3d down(0, 0, -1);
    const Eigen::Quaterniond q = facing(down, Eigen::Vector3d(0, 1, 0));
    const Eigen::Vector3d site = handle + kPadBehindSite * down;
    const int kettle = mj_name2id(env_.model(), mjOBJ_BODY, "kettle");
    const Eigen::Vector3d body(d->xpos[3 * static_cast<ptrdiff_t>(kettle)],
                               d->xpos[3 * static_cast<ptrdiff_t>(kettle) + 1],
                               d->xpos[3 * static_cast<ptrdiff_t>(kettle) + 2]);
    const Eigen::Vector3d goal(-0.23, 0.75, 1.62);
    const Eigen::Vector3d carry = goal - body;
    w.push_back({site + Eigen::Vector3d(0, 0, 0.14) + jitter(), q, kOpen, speed(1.6), 0.3,
                 kSettleTolerance});
    w.push_back({site, q, kOpen, speed(0.8), 0.3, kSettleTolerance});
    w.push_back({site, q, kClosed, speed(0.5), 0.3});
    const Eigen::Vector3d lift(0, 0, 0.08);
    w.push_back({site + lift, q, kClosed, speed(0.8), 0.0});
    w.push_back({site + lift + carry, q, kClosed, speed(2.0), 0.0});
    w.push_back({site + carry + Eigen::Vector3d(0, 0, 0.004), q, kClosed, speed(0.8), 0.2});
    release_and_back(Eigen::Vector3d(0, 0, 0.12));
  } else {
    throw std::invalid_argument("subtask: unknown kitchen subtask '" + subtask + "'");
  }
  transit(w.front().orientation);
  return w;
}

bool KitchenDemonstrator::follow(const std::vector<HandWaypoint>& waypoints,
                                 TrajectoryRecord& record) {
  std::normal_distribution<double> noise(0.0, style_.action_noise);
  HandWaypoint from{handPosition(), handOrientation(), env_.data()->qpos[kArmJoints], 0.0, 0.0};
  const double dt = env_.dt();
  for (const HandWaypoint& to : waypoints) {
    const int move_steps = std::max(1, static_cast<int>(std::lround(to.duration / dt)));
    const int hold_steps = static_cast<int>(std::lround(to.hold / dt));
    const int settle_steps = to.tolerance > 0.0 ? static_cast<int>(kMaxSettleSeconds / dt) : 0;
    for (int k = 1; k <= move_steps + hold_steps + settle_steps; ++k) {
      if (k > move_steps + hold_steps && (to.position - handPosition()).norm() < to.tolerance) {
        break;
      }
      // Smooth-step timing: the hand starts and stops gently.
      const double s = std::min(1.0, static_cast<double>(k) / move_steps);
      const double blend = s * s * (3.0 - 2.0 * s);
      HandWaypoint target = to;
      target.position = from.position + blend * (to.position - from.position);
      target.orientation = from.orientation.slerp(blend, to.orientation);
      Eigen::VectorXd action = actionToward(target);
      for (int i = 0; i < action.size(); ++i) action[i] += noise(rng_);
      action = action.cwiseMax(-1.0).cwiseMin(1.0);

      const Eigen::VectorXd observation = env_.observation();
      const Eigen::VectorXd state = env_.state();
      const StepResult step = env_.step(action);
      record.observations.insert(record.observations.end(), observation.data(),
                                 observation.data() + observation.size());
      record.actions.insert(record.actions.end(), action.data(), action.data() + action.size());
      record.states.insert(record.states.end(), state.data(), state.data() + state.size());
      record.rewards.push_back(static_cast<float>(step.reward));
      if (step.done()) return false;
    }
    from = to;
  }
  return true;
}

std::vector<bool> KitchenDemonstrator::run(const std::vector<std::string>& sequence,
                                           TrajectoryRecord& record) {
  record.obs_dim = env_.obsDim();
  record.action_dim = env_.actionDim();
  record.state_dim = env_.stateDim();
  std::uniform_real_distribution<double> speed(style_.speed_min, style_.speed_max);
  std::vector<bool> satisfied;
  bool running = true;
  for (const auto& subtask : sequence) {
    if (running) {
      speed_ = speed(rng_);
      running = follow(program(subtask), record);
    }
    satisfied.push_back(env_.spec().subtaskSatisfied(subtask, env_.state()));
  }
  return satisfied;
}

}  // namespace hmd_sim
