// Franka Kitchen against the published facts of D4RL's scene and its kitchen-*-v0 conventions
// (../shared/reference/scenes-and-datasets.md §4-§6, docs/kitchen.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scenes/kitchen/kitchen_env.h"

using hmd_sim::KitchenEnv;
using hmd_sim::ResetRequest;

namespace {

ResetRequest seeded(uint64_t seed) {
  ResetRequest request;
  request.seed = seed;
  return request;
}

int jointId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

Eigen::Vector3d geomAt(const KitchenEnv& env, const char* name) {
  const int id = mj_name2id(env.model(), mjOBJ_GEOM, name);
  EXPECT_GE(id, 0) << name;
  const mjtNum* p = env.data()->geom_xpos + 3 * static_cast<ptrdiff_t>(id);
  return {p[0], p[1], p[2]};
}

// Observation noise off, so observations equal the state.
void makeQuiet(KitchenEnv& env) {
  env.setObservationNoise(false);
  env.reset(seeded(0));
}

// The start state with some object coordinates replaced.
Eigen::VectorXd startWith(const KitchenEnv& env, const std::vector<std::pair<int, double>>& set) {
  Eigen::VectorXd state = Eigen::VectorXd::Zero(env.stateDim());
  state.head(KitchenEnv::kCoordinates) = env.spec().init_qpos;
  for (const auto& [index, value] : set) state[index] = value;
  return state;
}

}  // namespace

TEST(KitchenScene, HasD4rlsCoordinatesTimingAndPandaChain) {
  const KitchenEnv env("kitchen");
  const mjModel* m = env.model();
  EXPECT_EQ(m->nq, 30);
  EXPECT_EQ(m->nv, 29);
  EXPECT_EQ(m->nu, 9);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(env.frameSkip(), 40);
  EXPECT_NEAR(env.dt(), 0.08, 1e-12);
  EXPECT_EQ(env.episodeSteps(), 280);
  // D4RL's qpos order: robot 0-8, then the objects.
  const std::vector<std::pair<const char*, int>> order = {
      {"panda0_joint1", 0},   {"panda0_finger_joint2", 8}, {"knob_Joint_1", 9},
      {"burner_Joint_2", 12}, {"knob_Joint_4", 15},        {"lightswitch_joint", 17},
      {"light_joint", 18},    {"slidedoor_joint", 19},     {"leftdoorhinge", 20},
      {"rightdoorhinge", 21}, {"microjoint", 22},          {"kettle_root", 23}};
  for (const auto& [name, address] : order) {
    EXPECT_EQ(m->jnt_qposadr[jointId(m, name)], address) << name;
  }
  // chain0.xml's link offsets and joint ranges.
  const std::vector<std::pair<const char*, Eigen::Vector3d>> offsets = {
      {"panda0_link1", {0, 0, 0.333}},  {"panda0_link3", {0, -0.316, 0}},
      {"panda0_link4", {0.0825, 0, 0}}, {"panda0_link5", {-0.0825, 0.384, 0}},
      {"panda0_link7", {0.088, 0, 0}},  {"panda0_hand", {0, 0, 0.107}}};
  for (const auto& [body, offset] : offsets) {
    const int id = mj_name2id(m, mjOBJ_BODY, body);
    ASSERT_GE(id, 0) << body;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->body_pos[3 * id + k], offset[k], 1e-9) << body;
  }
  const std::vector<std::tuple<const char*, double, double>> ranges = {
      {"panda0_joint1", -2.8973, 2.8973}, {"panda0_joint2", -1.7628, 1.7628},
      {"panda0_joint4", -3.0718, -0.4},   {"panda0_joint6", -1.6573, 2.1127},
      {"panda0_finger_joint1", 0, 0.04},  {"microjoint", -2.094, 0},
      {"slidedoor_joint", 0, 0.44},       {"rightdoorhinge", 0, 1.57},
      {"knob_Joint_2", -1.57, 0},         {"burner_Joint_2", -0.009, 0},
      {"lightswitch_joint", -0.7, 0},     {"light_joint", -0.05, 0}};
  for (const auto& [name, low, high] : ranges) {
    const int j = jointId(m, name);
    EXPECT_TRUE(m->jnt_limited[j]) << name;
    EXPECT_NEAR(m->jnt_range[2 * static_cast<ptrdiff_t>(j)], low, 1e-9) << name;
    EXPECT_NEAR(m->jnt_range[2 * static_cast<ptrdiff_t>(j) + 1], high, 1e-9) << name;
  }
  // actuator0.xml: kp and force ranges; assets.xml: damping.
  const std::vector<std::tuple<int, double, double>> servos = {
      {0, 870, 87}, {3, 870, 87}, {4, 120, 12}, {6, 120, 12}, {7, 500, 70}, {8, 500, 70}};
  for (const auto& [i, kp, force] : servos) {
    EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN * static_cast<ptrdiff_t>(i)], kp) << i;
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * static_cast<ptrdiff_t>(i) + 1], force) << i;
  }
  EXPECT_DOUBLE_EQ(m->dof_damping[0], 100.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[5], 10.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[7], 5.0);
  // The couplings: knob = 174 x burner, light switch = 14 x light.
  ASSERT_EQ(m->neq, 5);
  EXPECT_DOUBLE_EQ(m->eq_data[mjNEQDATA * 0 + 1], 174.0);
  EXPECT_DOUBLE_EQ(m->eq_data[mjNEQDATA * 4 + 1], 14.0);
}

TEST(KitchenScene, PlacesTheHandlesWhereD4rlsWorldPosesPutThem) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  const std::vector<std::pair<const char*, Eigen::Vector3d>> handles = {
      {"micro_handle", {-0.642, 0.492, 1.792}},
      {"slide_handle", {-0.108, 0.607, 2.6}},
      {"rightdoor_handle", {-0.526, 0.582, 2.6}},
      {"knob2_grip", {-0.256, 0.658, 2.226}}};
  for (const auto& [geom, world] : handles) {
    EXPECT_LT((geomAt(env, geom) - world).norm(), 0.01) << geom;
  }
  const int kettle = mj_name2id(env.model(), mjOBJ_SITE, "kettle_handle_site");
  const mjtNum* handle = env.data()->site_xpos + 3 * static_cast<ptrdiff_t>(kettle);
  EXPECT_NEAR(handle[2], 1.6194 + 0.259, 0.005);  // the kettle's handle above its base
}

TEST(KitchenEnv, ObservesQposWithTheTaskSetsGoal) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  ASSERT_EQ(env.obsDim(), 60);
  EXPECT_EQ(env.taskSets(), (std::vector<std::string>{"partial", "mixed", "complete"}));
  EXPECT_EQ(env.taskSet(), "partial");
  Eigen::VectorXd obs = env.observation();
  for (int i = 0; i < 30; ++i) EXPECT_DOUBLE_EQ(obs[i], env.data()->qpos[i]) << i;
  // partial: microwave 22 = -0.75, light switch 17/18, slide 19 = 0.37, kettle 23-29.
  EXPECT_DOUBLE_EQ(obs[30 + 22], -0.75);
  EXPECT_DOUBLE_EQ(obs[30 + 19], 0.37);
  EXPECT_DOUBLE_EQ(obs[30 + 24], 0.75);
  EXPECT_DOUBLE_EQ(obs[30 + 11], 0.0);  // the bottom burner is not a partial subtask
  env.setTaskSet("mixed");
  obs = env.reset(seeded(0));
  EXPECT_DOUBLE_EQ(obs[30 + 11], -0.88);
  EXPECT_DOUBLE_EQ(obs[30 + 19], 0.0);
}

TEST(KitchenEnv, TurnsActionsIntoServoTargetsFromTheObservedPose) {
  KitchenEnv env("kitchen");  // observation noise on, as in D4RL
  env.reset(seeded(7));
  const Eigen::VectorXd observed = env.observation();
  Eigen::VectorXd action(9);
  action << 0.5, -1.0, 3.0, 0.2, -0.3, 1.0, -2.0, -1.0, 1.0;
  env.step(action);
  for (int i = 0; i < 9; ++i) {
    const double a = std::clamp(action[i], -1.0, 1.0);
    const auto& [low, high] = env.spec().position_bounds[i];
    double target = std::clamp(observed[i] + a * 2.0 * 0.08, low, high);
    target = std::clamp(target, env.model()->actuator_ctrlrange[2 * static_cast<ptrdiff_t>(i)],
                        env.model()->actuator_ctrlrange[2 * static_cast<ptrdiff_t>(i) + 1]);
    EXPECT_NEAR(env.data()->ctrl[i], target, 1e-12) << i;
  }
}

TEST(KitchenEnv, HoldsItsPoseUnderZeroActionsAndDrawsSeededNoise) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  const Eigen::VectorXd start = env.state();
  for (int t = 0; t < 50; ++t) env.step(Eigen::VectorXd::Zero(9));
  // Gravity is compensated, so zero velocity holds the arm (without it the arm sags 0.6 m).
  EXPECT_LT((env.state().head(7) - start.head(7)).cwiseAbs().maxCoeff(), 0.01);

  KitchenEnv noisy("kitchen");
  const Eigen::VectorXd a = noisy.reset(seeded(3));
  const Eigen::VectorXd exact = noisy.state().head(30);
  const Eigen::VectorXd b = noisy.reset(seeded(3));
  const Eigen::VectorXd c = noisy.reset(seeded(4));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (int i = 0; i < 30; ++i) {
    const double amplitude = i < 9 ? noisy.spec().robot_noise[i] : noisy.spec().object_noise[i - 9];
    EXPECT_LE(std::abs(a[i] - exact[i]), amplitude + 1e-12) << i;
  }
  EXPECT_GT((a.head(9) - exact.head(9)).norm(), 1e-4);
}

TEST(KitchenEnv, RewardsEachSubtaskOnceAndTerminatesWhenTheSetIsDone) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(9);
  // Microwave open (goal -0.75) and the bottom burner on: only the microwave counts for partial.
  env.setState(startWith(env, {{22, -0.8}, {11, -0.9}, {12, -0.9 / 174.0}}));
  hmd_sim::StepResult step = env.step(zero);
  EXPECT_DOUBLE_EQ(step.reward, 1.0);
  EXPECT_DOUBLE_EQ(step.info.at("microwave"), 1.0);
  EXPECT_DOUBLE_EQ(step.info.at("bottom_burner"), 1.0);
  EXPECT_DOUBLE_EQ(step.info.at("completed"), 1.0);
  EXPECT_DOUBLE_EQ(step.info.at("done_microwave"), 1.0);
  EXPECT_DOUBLE_EQ(step.info.at("done_kettle"), 0.0);
  EXPECT_EQ(step.info.count("done_bottom_burner"), 0u);  // not in partial's set
  EXPECT_EQ(env.remainingSubtasks(),
            (std::vector<std::string>{"kettle", "light_switch", "slide_cabinet"}));
  EXPECT_DOUBLE_EQ(env.step(zero).reward, 0.0);  // removed once done
  // Undone again: still done for the episode, as the return counted it.
  env.setState(startWith(env, {{22, 0.0}}));
  step = env.step(zero);
  EXPECT_DOUBLE_EQ(step.info.at("microwave"), 0.0);
  EXPECT_DOUBLE_EQ(step.info.at("done_microwave"), 1.0);
  EXPECT_FALSE(env.terminated());
  // The other three at their goals: three more, and the episode ends.
  Eigen::VectorXd done = startWith(env, {{22, -0.8}, {17, -0.69}, {18, -0.05}, {19, 0.37}});
  const Eigen::VectorXd kettle = (Eigen::VectorXd(7) << -0.23, 0.75, 1.62, 1, 0, 0, 0).finished();
  done.segment(23, 7) = kettle;
  env.setState(done);
  step = env.step(zero);
  EXPECT_DOUBLE_EQ(step.reward, 3.0);
  EXPECT_TRUE(step.terminated);
  EXPECT_THROW(env.step(zero), hmd_sim::EpisodeEndedError);

  // mixed counts the bottom burner.
  env.setTaskSet("mixed");
  env.reset(seeded(0));
  env.setState(startWith(env, {{11, -0.9}, {12, -0.9 / 174.0}}));
  EXPECT_DOUBLE_EQ(env.step(zero).reward, 1.0);
  EXPECT_EQ(env.referenceScores().normalize(2.0), 50.0);
}

TEST(KitchenEnv, CompletesEachSubtaskExactlyAtItsThreshold) {
  KitchenEnv env("kitchen");
  const double threshold = env.spec().bonus_threshold;
  for (const auto& subtask : env.spec().subtasks) {
    SCOPED_TRACE(subtask.name);
    // Off the goal along the subtask's first coordinate by just under and just over 0.3.
    Eigen::VectorXd coordinates = env.spec().init_qpos;
    for (size_t k = 0; k < subtask.indices.size(); ++k) {
      coordinates[subtask.indices[k]] = subtask.goal[k];
    }
    coordinates[subtask.indices[0]] = subtask.goal[0] + threshold - 1e-6;
    EXPECT_TRUE(env.spec().subtaskSatisfied(subtask.name, coordinates));
    coordinates[subtask.indices[0]] = subtask.goal[0] + threshold + 1e-6;
    EXPECT_FALSE(env.spec().subtaskSatisfied(subtask.name, coordinates));
  }
}

TEST(KitchenEnv, CouplesEachKnobToItsBurner) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  env.setState(startWith(env, {{11, -0.87}}));
  for (int t = 0; t < 5; ++t) env.step(Eigen::VectorXd::Zero(9));
  // The equality constraint drags the burner to knob / 174 (and the knob part of the way).
  EXPECT_NEAR(env.data()->qpos[11], 174.0 * env.data()->qpos[12], 0.02);
  EXPECT_LT(env.data()->qpos[12], -0.002);
}

TEST(KitchenEnv, RefusesBadInputNamingTheField) {
  KitchenEnv env("kitchen");
  makeQuiet(env);
  try {
    env.setTaskSet("breakfast");
    FAIL() << "an unknown task set was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("partial, mixed, complete"), std::string::npos);
  }
  EXPECT_EQ(env.taskSet(), "partial");
  EXPECT_THROW(env.reset(ResetRequest{0, std::nullopt, Eigen::Vector2d(1, 2)}),
               std::invalid_argument);
  EXPECT_THROW(env.reset(ResetRequest{0, Eigen::VectorXd::Zero(30), std::nullopt}),
               std::invalid_argument);
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(7)), std::invalid_argument);
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(9);
  bad[2] = std::nan("");
  EXPECT_THROW(env.step(bad), std::invalid_argument);
  // Scenes without task sets refuse one.
  EXPECT_THROW(hmd_sim::makeEnv("hopper")->setTaskSet("partial"), std::invalid_argument);

  // A scene file with a wrong field is refused with the field's name.
  const auto dir = std::filesystem::temp_directory_path() / "hmd_kitchen_spec_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(hmd_sim::defaultKitchenSceneDir() + "/kitchen.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "robot_noise: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "robot_noise: [0.01, 0.01]");
  std::ofstream(dir / "kitchen.yaml") << text;
  try {
    hmd_sim::loadKitchenSpec("kitchen", dir.string());
    FAIL() << "a short robot_noise was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot_noise"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(KitchenEnv, IsRegisteredAsItsOwnFamily) {
  EXPECT_EQ(hmd_sim::sceneFamily("kitchen"), "kitchen");
  EXPECT_EQ(hmd_sim::makeEnv("kitchen")->obsDim(), 60);
  const auto names = hmd_sim::knownSceneNames();
  EXPECT_EQ(names.back(), "kitchen");
}

TEST(KitchenAdapter, StateBoxHoldsTheJointsRangesAndLeavesTheGoalFree) {
  const auto kitchen = hmd_sim::makeSceneAdapter("kitchen");
  const hmd_sim::Bounds box = kitchen->stateBox();
  ASSERT_EQ(box.low.size(), 60);
  ASSERT_EQ(box.high.size(), 60);
  for (int d = 0; d < 9; ++d) {  // the Panda's seven joints and two fingers are all limited
    EXPECT_TRUE(std::isfinite(box.low[d]) && std::isfinite(box.high[d])) << "dim " << d;
    EXPECT_LT(box.low[d], box.high[d]) << "dim " << d;
  }
  for (int d = 30; d < 60; ++d) {
    EXPECT_TRUE(std::isinf(box.low[d]) && std::isinf(box.high[d])) << "goal dim " << d;
  }
  KitchenEnv env("kitchen");
  Eigen::VectorXd wild = env.reset(ResetRequest{1, std::nullopt, std::nullopt});
  ASSERT_TRUE(kitchen->stateFits(wild));
  wild.head(9).array() += 10.0;
  EXPECT_FALSE(kitchen->stateFits(wild));
  EXPECT_TRUE(kitchen->stateFits(wild.cwiseMax(box.low).cwiseMin(box.high)));
}
