// The Panda's URDF (for robot_state_publisher and rviz) against the kitchen scene's MJCF: parsed
// with urdfdom, every joint's origin, axis, type and limits and every link's mass must match the
// compiled MuJoCo model, so rviz draws the robot where the simulator has it.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <iterator>

#include "hmd_sim/scenes/kitchen/kitchen_env.h"

namespace {

const std::string kUrdf = hmd_sim::defaultKitchenSceneDir() + "/panda.urdf";

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

// Every way the URDF's joints and links differ from the compiled MJCF, one line each.
std::vector<std::string> mismatches(const urdf::ModelInterface& model, const mjModel* m) {
  std::vector<std::string> found;
  const auto report = [&](const std::string& what) { found.push_back(what); };
  if (model.getRoot()->name != "panda0_link0") report("root " + model.getRoot()->name);
  int joints = 0;
  for (const auto& [name, joint] : model.joints_) {
    ++joints;
    const int child = mj_name2id(m, mjOBJ_BODY, joint->child_link_name.c_str());
    if (child < 0) {
      report(name + ": child " + joint->child_link_name + " is no MJCF body");
      continue;
    }
    if (joint->parent_link_name != mj_id2name(m, mjOBJ_BODY, m->body_parentid[child])) {
      report(name + ": parent " + joint->parent_link_name);
    }
    // Origin: the child body's place and orientation in its parent.
    const urdf::Pose& origin = joint->parent_to_joint_origin_transform;
    const mjtNum* p = m->body_pos + 3 * static_cast<ptrdiff_t>(child);
    if (!near(origin.position.x, p[0], 1e-5) || !near(origin.position.y, p[1], 1e-5) ||
        !near(origin.position.z, p[2], 1e-5)) {
      report(name + ": origin xyz");
    }
    double w = 0, x = 0, y = 0, z = 0;
    origin.rotation.getQuaternion(x, y, z, w);
    const mjtNum* q = m->body_quat + 4 * static_cast<ptrdiff_t>(child);
    if (Eigen::Quaterniond(w, x, y, z).angularDistance(Eigen::Quaterniond(q[0], q[1], q[2], q[3])) >
        1e-5) {
      report(name + ": origin rpy");
    }
    if (joint->type == urdf::Joint::FIXED) {
      if (m->body_jntnum[child] != 0) report(name + ": fixed, but the MJCF body has a joint");
      continue;
    }
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m->jnt_bodyid[j] != child) {
      report(name + ": no MJCF joint of that name on " + joint->child_link_name);
      continue;
    }
    const auto type =
        m->jnt_type[j] == mjJNT_SLIDE ? urdf::Joint::PRISMATIC : urdf::Joint::REVOLUTE;
    if (joint->type != type) report(name + ": type");
    const mjtNum* a = m->jnt_axis + 3 * static_cast<ptrdiff_t>(j);
    if (!near(joint->axis.x, a[0], 1e-9) || !near(joint->axis.y, a[1], 1e-9) ||
        !near(joint->axis.z, a[2], 1e-9)) {
      report(name + ": axis");
    }
    if (!joint->limits ||
        !near(joint->limits->lower, m->jnt_range[2 * static_cast<ptrdiff_t>(j)], 1e-6) ||
        !near(joint->limits->upper, m->jnt_range[2 * static_cast<ptrdiff_t>(j) + 1], 1e-6)) {
      report(name + ": limits");
    }
  }
  if (joints != 10) {
    report("expected 10 joints (7 arm, the hand, 2 fingers), got " + std::to_string(joints));
  }
  for (const auto& [name, link] : model.links_) {
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (body < 0) {
      report(name + ": no MJCF body");
    } else if (!link->inertial || !near(link->inertial->mass, m->body_mass[body], 1e-5)) {
      report(name + ": mass");
    }
    if (link->visual_array.empty()) report(name + ": nothing to draw");
  }
  return found;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += "\n  " + line;
  return text;
}

}  // namespace

TEST(PandaUrdf, MatchesTheSceneKinematicsJointByJoint) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(model) << kUrdf;
  const hmd_sim::KitchenEnv env("kitchen");
  const std::vector<std::string> found = mismatches(*model, env.model());
  EXPECT_TRUE(found.empty()) << kUrdf << " differs from the MJCF:" << joined(found);
}

TEST(PandaUrdf, TheCheckSeesAMovedJointAndATurnedAxis) {
  std::ifstream in(kUrdf);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  };
  replace("<origin xyz=\"0 0 0.333\"", "<origin xyz=\"0 0 0.343\"");
  replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>");  // the left finger's slide
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  ASSERT_TRUE(model);
  const hmd_sim::KitchenEnv env("kitchen");
  const std::vector<std::string> found = mismatches(*model, env.model());
  EXPECT_EQ(found,
            (std::vector<std::string>{"panda0_finger_joint1: axis", "panda0_joint1: origin xyz"}))
      << joined(found);
}
