// Hopper and Walker2d against gym's published model facts and D4RL's reward, termination and
// reset conventions (../shared/reference/scenes-and-datasets.md §1, docs/scenes.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scenes/locomotion/locomotion_env.h"

using hmd_sim::LocomotionEnv;
using hmd_sim::ResetRequest;

namespace {

constexpr double kDeg = M_PI / 180.0;

int bodyId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

int jointId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

void expectRange(const mjModel* m, const char* joint, double low_deg, double high_deg) {
  const int j = jointId(m, joint);
  EXPECT_TRUE(m->jnt_limited[j]) << joint;
  EXPECT_NEAR(m->jnt_range[2 * j], low_deg * kDeg, 1e-12) << joint;
  EXPECT_NEAR(m->jnt_range[2 * j + 1], high_deg * kDeg, 1e-12) << joint;
}

// World position of a joint's anchor at the initial pose: gym's file states these directly.
Eigen::Vector3d anchorAtRest(const LocomotionEnv& env, const char* joint) {
  const int j = jointId(env.model(), joint);
  const mjtNum* a = env.data()->xanchor + 3 * j;
  return {a[0], a[1], a[2]};
}

Eigen::VectorXd restState(const LocomotionEnv& env) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(env.stateDim());
  for (int i = 0; i < env.model()->nq; ++i) s[i] = env.model()->qpos0[i];
  return s;
}

// Sets the rest state with entry `index` replaced by `value` and says whether it terminates.
bool terminatesWith(LocomotionEnv& env, int index, double value) {
  Eigen::VectorXd s = restState(env);
  s[index] = value;
  env.setState(s);
  return env.terminated();
}

}  // namespace

TEST(LocomotionEnv, HopperModelHasGymsMassesJointsAndActuators) {
  const LocomotionEnv env("hopper");
  const mjModel* m = env.model();
  EXPECT_EQ(m->nq, 6);
  EXPECT_EQ(m->nv, 6);
  EXPECT_EQ(m->nu, 3);
  EXPECT_EQ(env.obsDim(), 11);
  EXPECT_EQ(env.stateDim(), 12);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_EQ(env.frameSkip(), 4);
  EXPECT_DOUBLE_EQ(env.dt(), 0.008);
  EXPECT_EQ(env.episodeSteps(), 1000);
  EXPECT_NEAR(m->body_mass[bodyId(m, "torso")], 3.6652, 1e-4);
  EXPECT_NEAR(m->body_mass[bodyId(m, "thigh")], 4.0579, 1e-4);
  EXPECT_NEAR(m->body_mass[bodyId(m, "leg")], 2.7814, 1e-4);
  EXPECT_NEAR(m->body_mass[bodyId(m, "foot")], 5.3156, 1e-4);
  EXPECT_NEAR(mj_getTotalmass(m), 15.82, 5e-3);
  expectRange(m, "thigh_joint", -150, 0);
  expectRange(m, "leg_joint", -150, 0);
  expectRange(m, "foot_joint", -45, 45);
  for (const char* root : {"rootx", "rootz", "rooty"}) {
    const int j = jointId(m, root);
    EXPECT_FALSE(m->jnt_limited[j]) << root;
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.0) << root;
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], 0.0) << root;
  }
  const int thigh = jointId(m, "thigh_joint");
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[thigh]], 1.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[thigh]], 1.0);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 200.0);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -1.0);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 1.0);
  }
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * mj_name2id(m, mjOBJ_GEOM, "foot_geom")], 2.0);
  // rootz's ref: qpos[1] is the torso's absolute height, 1.25 at rest.
  EXPECT_DOUBLE_EQ(m->qpos0[1], 1.25);
}

TEST(LocomotionEnv, LocalFramesPutJointsAndGeomsWhereGymsWorldCoordinatesDo) {
  LocomotionEnv env("hopper");
  env.setState(restState(env));
  EXPECT_TRUE(anchorAtRest(env, "rooty").isApprox(Eigen::Vector3d(0, 0, 1.25), 1e-12));
  EXPECT_TRUE(anchorAtRest(env, "thigh_joint").isApprox(Eigen::Vector3d(0, 0, 1.05), 1e-12));
  EXPECT_TRUE(anchorAtRest(env, "leg_joint").isApprox(Eigen::Vector3d(0, 0, 0.6), 1e-12));
  const Eigen::Vector3d foot = anchorAtRest(env, "foot_joint");
  EXPECT_NEAR(foot.z(), 0.1, 1e-12);
  // The foot capsule runs from x = -0.13 to 0.26 at height 0.1: its centre is at x = 0.065.
  const int g = mj_name2id(env.model(), mjOBJ_GEOM, "foot_geom");
  EXPECT_NEAR(env.data()->geom_xpos[3 * g], 0.065, 1e-12);
  EXPECT_NEAR(env.data()->geom_xpos[3 * g + 2], 0.1, 1e-12);

  LocomotionEnv walker("walker2d");
  walker.setState(restState(walker));
  for (const char* joint : {"thigh_joint", "thigh_left_joint"}) {
    EXPECT_TRUE(anchorAtRest(walker, joint).isApprox(Eigen::Vector3d(0, 0, 1.05), 1e-12));
  }
  for (const char* joint : {"foot_joint", "foot_left_joint"}) {
    EXPECT_NEAR(anchorAtRest(walker, joint).z(), 0.1, 1e-12) << joint;
  }
  const int right = mj_name2id(walker.model(), mjOBJ_GEOM, "foot_geom");
  EXPECT_NEAR(walker.data()->geom_xpos[3 * right], 0.1, 1e-12);
}

TEST(LocomotionEnv, Walker2dModelHasGymsMassesJointsAndActuators) {
  const LocomotionEnv env("walker2d");
  const mjModel* m = env.model();
  EXPECT_EQ(m->nq, 9);
  EXPECT_EQ(m->nv, 9);
  EXPECT_EQ(m->nu, 6);
  EXPECT_EQ(env.obsDim(), 17);
  EXPECT_EQ(env.stateDim(), 18);
  EXPECT_DOUBLE_EQ(env.dt(), 0.008);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_NEAR(m->body_mass[bodyId(m, "torso")], 3.6652, 1e-4);
  for (const char* thigh : {"thigh", "thigh_left"}) {
    EXPECT_NEAR(m->body_mass[bodyId(m, thigh)], 4.0579, 1e-4);
  }
  for (const char* leg : {"leg", "leg_left"}) {
    EXPECT_NEAR(m->body_mass[bodyId(m, leg)], 2.7814, 1e-4);
  }
  for (const char* foot : {"foot", "foot_left"}) {
    EXPECT_NEAR(m->body_mass[bodyId(m, foot)], 3.1667, 1e-4);
  }
  EXPECT_NEAR(mj_getTotalmass(m), 23.677, 5e-3);
  for (const char* side : {"", "_left"}) {
    expectRange(m, ("thigh" + std::string(side) + "_joint").c_str(), -150, 0);
    expectRange(m, ("leg" + std::string(side) + "_joint").c_str(), -150, 0);
    expectRange(m, ("foot" + std::string(side) + "_joint").c_str(), -45, 45);
  }
  const int thigh = jointId(m, "thigh_joint");
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[thigh]], 0.01);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[thigh]], 0.1);
  const char* order[] = {"thigh_joint",      "leg_joint",      "foot_joint",
                         "thigh_left_joint", "leg_left_joint", "foot_left_joint"};
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 100.0);
    EXPECT_EQ(m->actuator_trnid[2 * a], jointId(m, order[a])) << "actuator " << a;
  }
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * mj_name2id(m, mjOBJ_GEOM, "foot_left_geom")], 1.9);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * mj_name2id(m, mjOBJ_GEOM, "foot_geom")], 0.9);
}

TEST(LocomotionEnv, ObservationDropsXAndClipsVelocitiesWhileStateKeepsBoth) {
  LocomotionEnv env("hopper");
  Eigen::VectorXd state = restState(env);
  state[0] = 3.5;        // x
  state[6 + 0] = 25.0;   // x velocity
  state[6 + 3] = -12.0;  // thigh velocity
  state[6 + 4] = 4.0;
  env.setState(state);
  const Eigen::VectorXd obs = env.observation();
  ASSERT_EQ(obs.size(), 11);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(obs[i], state[i + 1]) << i;
  EXPECT_DOUBLE_EQ(obs[5], 10.0);
  EXPECT_DOUBLE_EQ(obs[5 + 3], -10.0);
  EXPECT_DOUBLE_EQ(obs[5 + 4], 4.0);
  EXPECT_EQ(env.state(), state);
  const hmd_sim::Bounds bounds = env.observationBounds();
  EXPECT_TRUE(std::isinf(bounds.high[0]));
  EXPECT_DOUBLE_EQ(bounds.high[10], 10.0);
  EXPECT_DOUBLE_EQ(bounds.low[5], -10.0);
}

TEST(LocomotionEnv, RewardIsForwardVelocityPlusHealthyBonusMinusControlCost) {
  for (const char* scene : {"hopper", "walker2d"}) {
    LocomotionEnv env(scene);
    env.reset(ResetRequest{7, std::nullopt, std::nullopt});
    Eigen::VectorXd action = Eigen::VectorXd::Constant(env.actionDim(), 0.3);
    action[0] = -0.8;
    action[1] = 2.5;  // clipped to 1.0 before it acts and before it is charged
    double cost = 0.0;
    for (int i = 0; i < action.size(); ++i) {
      const double a = std::clamp(action[i], -1.0, 1.0);
      cost += a * a;
    }
    const double x_before = env.state()[0];
    const auto result = env.step(action);
    const double x_after = env.state()[0];
    const double expected = (x_after - x_before) / 0.008 + 1.0 - 1e-3 * cost;
    EXPECT_NEAR(result.reward, expected, 1e-12) << scene;
    EXPECT_NE(x_after, x_before) << scene;
    EXPECT_NEAR(result.info.at("x_velocity"), (x_after - x_before) / 0.008, 1e-12) << scene;
    EXPECT_DOUBLE_EQ(result.info.at("x_position"), x_after) << scene;

    // Clipping: the same step with the action already at the bound gives the same physics.
    LocomotionEnv clipped(scene);
    clipped.reset(ResetRequest{7, std::nullopt, std::nullopt});
    Eigen::VectorXd bounded = action.cwiseMax(-1.0).cwiseMin(1.0);
    EXPECT_EQ(clipped.step(bounded).observation, result.observation) << scene;
  }
}

TEST(LocomotionEnv, HopperTerminatesExactlyAtEachHealthyBound) {
  LocomotionEnv env("hopper");
  const auto terminatedAt = [&](int index, double value) {
    return terminatesWith(env, index, value);
  };
  EXPECT_FALSE(terminatedAt(1, 0.7 + 1e-9));
  EXPECT_TRUE(terminatedAt(1, 0.7));
  EXPECT_FALSE(terminatedAt(2, 0.2 - 1e-9));
  EXPECT_TRUE(terminatedAt(2, 0.2));
  EXPECT_FALSE(terminatedAt(2, -0.2 + 1e-9));
  EXPECT_TRUE(terminatedAt(2, -0.2));
  // Every |qpos[2:]| and |qvel| must stay below 100 (x and z positions are exempt).
  EXPECT_FALSE(terminatedAt(0, 500.0));
  EXPECT_FALSE(terminatedAt(6 + 3, 100.0 - 1e-9));
  EXPECT_TRUE(terminatedAt(6 + 3, 100.0));
  EXPECT_TRUE(terminatedAt(6 + 0, -100.0));
  EXPECT_FALSE(terminatedAt(1, 50.0));  // no upper height bound
}

TEST(LocomotionEnv, Walker2dTerminatesExactlyAtEachHealthyBound) {
  LocomotionEnv env("walker2d");
  const auto terminatedAt = [&](int index, double value) {
    return terminatesWith(env, index, value);
  };
  EXPECT_FALSE(terminatedAt(1, 0.8 + 1e-9));
  EXPECT_TRUE(terminatedAt(1, 0.8));
  EXPECT_FALSE(terminatedAt(1, 2.0 - 1e-9));
  EXPECT_TRUE(terminatedAt(1, 2.0));
  EXPECT_FALSE(terminatedAt(2, 1.0 - 1e-9));
  EXPECT_TRUE(terminatedAt(2, 1.0));
  EXPECT_TRUE(terminatedAt(2, -1.0));
  EXPECT_FALSE(terminatedAt(9 + 4, 500.0));  // Walker2d has no state-magnitude check
}

TEST(LocomotionEnv, RandomActionsFallTerminateAndRefuseFurtherSteps) {
  for (const char* scene : {"hopper", "walker2d"}) {
    LocomotionEnv env(scene);
    env.reset(ResetRequest{1, std::nullopt, std::nullopt});
    std::mt19937_64 rng(0);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    hmd_sim::StepResult result;
    int steps = 0;
    while (!result.done()) {
      Eigen::VectorXd action(env.actionDim());
      for (int i = 0; i < action.size(); ++i) action[i] = uniform(rng);
      result = env.step(action);
      ++steps;
    }
    EXPECT_TRUE(result.terminated) << scene;
    EXPECT_FALSE(result.truncated) << scene;
    EXPECT_LT(steps, env.episodeSteps()) << scene;
    EXPECT_FALSE(env.isHealthy()) << scene;
    const Eigen::VectorXd after = env.state();
    EXPECT_THROW(env.step(Eigen::VectorXd::Zero(env.actionDim())), hmd_sim::EpisodeEndedError);
    EXPECT_EQ(env.state(), after);
    env.reset(ResetRequest{2, std::nullopt, std::nullopt});
    EXPECT_FALSE(env.done());
    EXPECT_NO_THROW(env.step(Eigen::VectorXd::Zero(env.actionDim())));
  }
}

TEST(LocomotionEnv, TruncatesAtTheTimeLimitNotTerminates) {
  hmd_sim::LocomotionSpec spec = hmd_sim::loadLocomotionSpec("hopper");
  spec.episode_steps = 5;
  LocomotionEnv env(spec);
  env.reset(ResetRequest{0, std::nullopt, std::nullopt});
  hmd_sim::StepResult result;
  for (int t = 0; t < 5; ++t) {
    ASSERT_FALSE(result.done()) << t;
    result = env.step(Eigen::VectorXd::Zero(3));
  }
  EXPECT_TRUE(result.truncated);
  EXPECT_FALSE(result.terminated);
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(3)), hmd_sim::EpisodeEndedError);
}

TEST(LocomotionEnv, ResetIsGymsNoisyPoseAndDeterministicForASeed) {
  LocomotionEnv a("walker2d");
  LocomotionEnv b("walker2d");
  a.reset(ResetRequest{42, std::nullopt, std::nullopt});
  b.reset(ResetRequest{42, std::nullopt, std::nullopt});
  EXPECT_EQ(a.state(), b.state());
  const Eigen::VectorXd rest = restState(a);
  const Eigen::VectorXd noise = a.state() - rest;
  EXPECT_LE(noise.cwiseAbs().maxCoeff(), 0.005);
  EXPECT_GT(noise.cwiseAbs().maxCoeff(), 0.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int t = 0; t < 40; ++t) {
    Eigen::VectorXd action(6);
    for (int i = 0; i < 6; ++i) action[i] = uniform(rng);
    const auto ra = a.step(action);
    const auto rb = b.step(action);
    ASSERT_EQ(ra.observation, rb.observation) << t;
    ASSERT_EQ(ra.reward, rb.reward) << t;
    if (ra.done()) break;
  }
  b.reset(ResetRequest{43, std::nullopt, std::nullopt});
  a.reset(ResetRequest{42, std::nullopt, std::nullopt});
  EXPECT_NE(a.state(), b.state());
}

// MuJoCo warm-starts its constraint solver from the previous step's accelerations, which qpos
// and qvel do not carry: a replayed step agrees to solver tolerance, not bit for bit (as in gym).
TEST(LocomotionEnv, SetStateThenStepReplaysATransition) {
  LocomotionEnv env("hopper");
  env.reset(ResetRequest{5, std::nullopt, std::nullopt});
  const Eigen::VectorXd action = Eigen::Vector3d(0.2, -0.4, 0.6);
  for (int t = 0; t < 10; ++t) env.step(action);
  const Eigen::VectorXd before = env.state();
  const auto first = env.step(action);
  env.setState(before);
  const auto replay = env.step(action);
  EXPECT_LT((replay.observation - first.observation).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(replay.reward, first.reward, 1e-6);
}

TEST(LocomotionEnv, BadInputIsRejectedAndChangesNothing) {
  LocomotionEnv env("hopper");
  env.reset(ResetRequest{0, std::nullopt, std::nullopt});
  const Eigen::VectorXd before = env.state();
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(env.step(Eigen::Vector3d(0.0, NAN, 0.0)), std::invalid_argument);
  EXPECT_THROW(env.setState(Eigen::VectorXd::Zero(11)), std::invalid_argument);
  Eigen::VectorXd infinite = before;
  infinite[4] = INFINITY;
  EXPECT_THROW(env.setState(infinite), std::invalid_argument);
  EXPECT_THROW(env.reset(ResetRequest{0, Eigen::VectorXd::Zero(6), std::nullopt}),
               std::invalid_argument);
  try {
    env.reset(ResetRequest{0, std::nullopt, Eigen::Vector2d(1.0, 1.0)});
    FAIL() << "a goal on a locomotion scene was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no goal"), std::string::npos) << e.what();
  }
  EXPECT_EQ(env.state(), before);
  EXPECT_EQ(env.stepIndex(), 0);
  EXPECT_FALSE(env.hasGoal());
  EXPECT_EQ(env.goal().size(), 0);
}

TEST(LocomotionEnv, SceneFilesAreValidatedNamingFileAndField) {
  try {
    hmd_sim::loadLocomotionSpec("cheetah");
    FAIL() << "unknown scene accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hopper, walker2d"), std::string::npos) << e.what();
  }
  const auto dir = std::filesystem::temp_directory_path() / "hmd_locomotion_spec_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(hmd_sim::defaultLocomotionSceneDir() + "/hopper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("healthy_z: [0.7, .inf]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("healthy_z: [0.7, .inf]").size(), "healthy_z: [0.7]");
  std::ofstream(dir / "hopper.yaml") << text;
  try {
    hmd_sim::loadLocomotionSpec("hopper", dir.string());
    FAIL() << "malformed healthy_z accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'healthy_z'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hopper.yaml"), std::string::npos) << e.what();
  }
  // The model file resolves beside the scene file: none there.
  std::ofstream(dir / "hopper.yaml") << std::string(text).replace(
      text.find("healthy_z: [0.7]"), std::string("healthy_z: [0.7]").size(),
      "healthy_z: [0.7, .inf]");
  EXPECT_THROW(LocomotionEnv(hmd_sim::loadLocomotionSpec("hopper", dir.string())),
               hmd_sim::MujocoError);
  std::filesystem::remove_all(dir);
}

TEST(SceneRegistry, MakesEveryFamilysScenesAndNamesTheKnownOnes) {
  const auto names = hmd_sim::knownSceneNames();
  for (const char* scene : {"maze2d-umaze", "maze2d-large", "hopper", "walker2d"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), scene), names.end()) << scene;
  }
  EXPECT_EQ(hmd_sim::sceneFamily("hopper"), "locomotion");
  EXPECT_EQ(hmd_sim::sceneFamily("maze2d-large"), "maze2d");
  EXPECT_EQ(hmd_sim::makeEnv("hopper")->obsDim(), 11);
  EXPECT_EQ(hmd_sim::makeEnv("walker2d")->actionDim(), 6);
  EXPECT_EQ(hmd_sim::makeEnv("maze2d-umaze")->obsDim(), 4);
  EXPECT_TRUE(hmd_sim::makeEnv("maze2d-umaze")->hasGoal());
  try {
    hmd_sim::makeEnv("ant");
    FAIL() << "unknown scene accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walker2d"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maze2d-large"), std::string::npos) << e.what();
  }
}

TEST(MujocoEnv, GeomShapesSitInTheirBodyFrames) {
  const LocomotionEnv env("hopper");
  const auto shapes = env.geomShapes();
  ASSERT_EQ(shapes.size(), 5U);  // floor, torso, thigh, leg, foot
  EXPECT_EQ(shapes[0].kind, hmd_sim::SceneShape::Kind::kPlane);
  EXPECT_EQ(shapes[0].body, "");
  const auto& foot = shapes[4];
  EXPECT_EQ(foot.body, "foot");
  EXPECT_EQ(foot.kind, hmd_sim::SceneShape::Kind::kCapsule);
  EXPECT_NEAR(foot.extents.x(), 0.12, 1e-12);
  EXPECT_NEAR(foot.extents.z(), 0.39, 1e-12);
  EXPECT_NEAR(foot.position.x(), 0.065, 1e-12);
  EXPECT_EQ(env.jointNames(), (std::vector<std::string>{"rootx", "rootz", "rooty", "thigh_joint",
                                                        "leg_joint", "foot_joint"}));
}
