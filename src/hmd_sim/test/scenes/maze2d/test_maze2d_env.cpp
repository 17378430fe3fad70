#include <gtest/gtest.h>

#include <random>

#include "hmd_sim/scenes/maze2d/maze2d_env.h"

using hmd_sim::Maze2dEnv;
using hmd_sim::Maze2dPhysics;
using hmd_sim::ResetRequest;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

}  // namespace

TEST(Maze2dEnv, ModelHasD4rlPhysics) {
  const Maze2dEnv env("maze2d-large");
  const mjModel* m = env.model();
  EXPECT_EQ(m->nq, 2);
  EXPECT_EQ(m->nu, 2);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(m->opt.gravity[2], 0.0);
  EXPECT_NEAR(m->body_mass[1], 4.0 / 3.0 * M_PI * 1e-3 * 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(m->dof_damping[0], 1.0);
  EXPECT_DOUBLE_EQ(m->actuator_gear[0], 100.0);
}

// MuJoCo's Euler integrator treats joint damping implicitly: m (v' - v) = h (F - b v'), then
// x' = x + h v'. With the action held constant that recurrence is the exact discrete solution.
TEST(Maze2dEnv, FreeMotionFollowsTheDampedPointMass) {
  Maze2dEnv env("maze2d-large");
  env.reset(ResetRequest{0, vec({3.0, 1.0, 0.0, 0.0}), std::nullopt});
  const double m = env.model()->body_mass[1];
  const double h = Maze2dPhysics::kTimestep;
  const double b = Maze2dPhysics::kDamping;
  const double a = 0.02;  // small enough that the agent stays in the open corridor
  const double force = Maze2dPhysics::kGear * a;
  double y = 1.0;
  double v = 0.0;
  for (int t = 0; t < 300; ++t) {
    const auto result = env.step(vec({0.0, a}));
    v = (m * v + h * force) / (m + h * b);
    y += h * v;
    ASSERT_NEAR(result.observation[1], y, 1e-6) << "step " << t;
    ASSERT_NEAR(result.observation[3], v, 1e-6) << "step " << t;
    ASSERT_NEAR(result.observation[0], 3.0, 1e-12);
  }
  // The continuous solution v(t) = F/b (1 - exp(-b t / m)) agrees to O(h).
  const double t_end = 300 * h;
  EXPECT_NEAR(v, force / b * (1.0 - std::exp(-b * t_end / m)), 1e-3);
}

TEST(Maze2dEnv, VelocityIsClippedBeforeEachStep) {
  Maze2dEnv env("maze2d-large");
  env.reset(ResetRequest{0, vec({3.0, 1.0, 0.0, 20.0}), std::nullopt});
  const auto result = env.step(vec({0.0, 0.0}));
  const double m = env.model()->body_mass[1];
  const double h = Maze2dPhysics::kTimestep;
  EXPECT_NEAR(result.observation[3], m * Maze2dPhysics::kMaxSpeed / (m + h), 1e-9);
}

TEST(Maze2dEnv, WallsAreNeverPenetrated) {
  for (const char* scene : {"maze2d-large", "maze2d-umaze"}) {
    Maze2dEnv env(scene);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    // One long random walk: no time limit.
    env.reset(ResetRequest{1, std::nullopt, std::nullopt, /*time_limit=*/false});
    double min_clearance = 1.0;
    for (int t = 0; t < 100000; ++t) {
      const double ax = uniform(rng);
      const double ay = uniform(rng);
      // Hold each random action for a while so the agent hits walls at full speed.
      for (int k = 0; k < 10 && t < 100000; ++k, ++t) {
        const auto result = env.step(vec({ax, ay}));
        min_clearance =
            std::min(min_clearance, env.layout().clearance(result.observation.head<2>()));
      }
    }
    // D4RL's soft contacts let the sphere sink up to ~5 cm into a wall at full speed; its centre
    // never gets near a wall, let alone through one.
    EXPECT_GT(min_clearance, Maze2dPhysics::kRadius - Maze2dPhysics::kMaxContactPenetration)
        << scene;
  }
}

TEST(Maze2dEnv, RewardIsOneExactlyWithinHalfAUnit) {
  Maze2dEnv env("maze2d-large");
  const Eigen::Vector2d goal(7.0, 9.0);
  env.reset(ResetRequest{0, vec({7.0, 9.5}), std::nullopt});
  EXPECT_EQ(env.goal(), goal);
  EXPECT_DOUBLE_EQ(env.goalReward(), 1.0);
  env.setState(vec({7.0, 9.5 + 1e-6, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(env.goalReward(), 0.0);
  env.setState(vec({7.0, 8.5, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(env.goalReward(), 1.0);
  // A step's reward is the sparse reward of the state it reaches.
  EXPECT_DOUBLE_EQ(env.step(vec({0.0, 0.0})).reward, env.goalReward());
  EXPECT_DOUBLE_EQ(env.reward(), env.goalReward());
}

TEST(Maze2dEnv, NeverTerminatesAndTruncatesAtItsTimeLimit) {
  Maze2dEnv env("maze2d-umaze");
  env.reset(ResetRequest{3, std::nullopt, std::nullopt});
  EXPECT_TRUE(env.hasGoal());
  for (int t = 1; t < env.episodeSteps(); ++t) {
    const auto result = env.step(vec({0.3, -0.2}));
    ASSERT_FALSE(result.terminated) << t;
    ASSERT_FALSE(result.truncated) << t;
  }
  const auto last = env.step(vec({0.3, -0.2}));
  EXPECT_FALSE(last.terminated);
  EXPECT_TRUE(last.truncated);
  EXPECT_TRUE(last.done());
  const Eigen::VectorXd after = env.state();
  EXPECT_THROW(env.step(vec({0.0, 0.0})), hmd_sim::EpisodeEndedError);
  EXPECT_EQ(env.state(), after);
  EXPECT_EQ(env.stepIndex(), env.episodeSteps());

  // Without a time limit (a collection stream) the same episode runs on.
  env.reset(ResetRequest{3, std::nullopt, std::nullopt, /*time_limit=*/false});
  for (int t = 0; t < env.episodeSteps() + 10; ++t) ASSERT_FALSE(env.step(vec({0.0, 0.0})).done());
  EXPECT_EQ(env.stepIndex(), env.episodeSteps() + 10);
}

TEST(Maze2dEnv, BadInputIsRejectedAndChangesNothing) {
  Maze2dEnv env("maze2d-large");
  env.reset(ResetRequest{0, vec({1.0, 1.0, 0.5, 0.0}), std::nullopt});
  const Eigen::VectorXd before = env.state();
  EXPECT_THROW(env.step(vec({0.0})), std::invalid_argument);
  EXPECT_THROW(env.step(vec({NAN, 0.0})), std::invalid_argument);
  EXPECT_THROW(env.step(vec({0.0, INFINITY})), std::invalid_argument);
  EXPECT_THROW(env.setState(vec({1.0, 1.0, 0.0})), std::invalid_argument);
  EXPECT_THROW(env.reset(ResetRequest{0, vec({1.0, 1.0, 0.0}), std::nullopt}),
               std::invalid_argument);
  EXPECT_EQ(env.state(), before);
  EXPECT_EQ(env.stepIndex(), 0);
  try {
    env.reset(ResetRequest{0, vec({0.0, 0.0}), std::nullopt});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall cell (0, 0)"), std::string::npos) << e.what();
  }
  try {
    env.reset(ResetRequest{0, std::nullopt, vec({20.0, 3.0})});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("off the map"), std::string::npos) << e.what();
  }
  EXPECT_THROW(env.reset(ResetRequest{0, vec({1.0, 0.52}), std::nullopt}), std::invalid_argument);
  EXPECT_EQ(env.state(), before);
}

TEST(Maze2dEnv, RandomResetIsSeededAndInFreeSpace) {
  Maze2dEnv a("maze2d-giant");
  Maze2dEnv b("maze2d-giant");
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const auto sa = a.reset(ResetRequest{seed, std::nullopt, std::nullopt});
    const auto sb = b.reset(ResetRequest{seed, std::nullopt, std::nullopt});
    EXPECT_EQ(sa, sb);
    EXPECT_GT(a.layout().clearance(sa.head<2>()), 0.3);
  }
}
