#include <gtest/gtest.h>

#include <cmath>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/training/continuous_join.h"
#include "hmd_planner/training/trajectory_dataset.h"
#include "hmd_sim/scene_registry.h"

using hmd_planner::Normalizer;
using hmd_planner::TrajectoryDataset;
using hmd_planner::WindowSampler;
using hmd_planner::WindowSpec;

namespace {

std::vector<hmd_sim::TrajectoryRecord> smallData() {
  return hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(4000, 0, 2);
}

double mazeGap() { return hmd_sim::makeSceneAdapter("maze2d-umaze")->continuationGap(); }

}  // namespace

TEST(Normalizer, LimitsMapToMinusOneOneAndBack) {
  const auto data = torch::tensor({{0.0F, 10.0F}, {2.0F, 20.0F}, {1.0F, 15.0F}});
  const auto n = Normalizer::fit(Normalizer::Kind::kLimits, data);
  const auto x = n.normalize(data);
  EXPECT_TRUE(torch::allclose(x, torch::tensor({{-1.0F, -1.0F}, {1.0F, 1.0F}, {0.0F, 0.0F}})));
  EXPECT_TRUE(torch::allclose(n.unnormalize(x), data));
  EXPECT_TRUE(torch::allclose(n.unnormalize(torch::tensor({{3.0F, -4.0F}})),
                              torch::tensor({{2.0F, 10.0F}})));  // clamped to the range first
}

TEST(Normalizer, GaussianUsesPopulationStdAndSurvivesYaml) {
  const auto data = torch::tensor({{1.0F, 5.0F}, {3.0F, 5.0F}});
  const auto n = Normalizer::fit(Normalizer::Kind::kGaussian, data);
  EXPECT_TRUE(torch::allclose(n.normalize(data), torch::tensor({{-1.0F, 0.0F}, {1.0F, 0.0F}})));
  YAML::Emitter out;
  n.save(out);
  const auto back = Normalizer::load(YAML::Load(out.c_str()), "test");
  EXPECT_TRUE(torch::allclose(back.normalize(data), n.normalize(data)));
  EXPECT_THROW(Normalizer::load(YAML::Load("{kind: limits, offset: [0], scale: [0]}"), "test"),
               std::invalid_argument);
  EXPECT_THROW(Normalizer::parseKind("minmax"), std::invalid_argument);
}

TEST(WindowSampler, WindowsAreContiguousRowsAtTheirStride) {
  const auto records = smallData();
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  EXPECT_EQ(dataset.transitions(), 4000);
  WindowSampler sampler(dataset, WindowSpec{5, 3, false}, 0);
  const auto windows = sampler.sample(64);
  ASSERT_EQ(windows.sizes(), (std::vector<int64_t>{64, 5, 4}));
  // Unnormalised, consecutive states of a stride-3 window are at most 3 steps of motion apart.
  const auto states = dataset.normalizer().unnormalizeColumns(windows, 2);
  const auto step = (states.slice(1, 1) - states.slice(1, 0, -1)).narrow(2, 0, 2).norm(2, 2);
  EXPECT_LE(step.max().item<float>(), 3 * 0.05F * std::sqrt(2.0F) + 1e-4F);
  EXPECT_LE(windows.abs().max().item<float>(), 1.0F + 1e-6F);
  const auto with_actions = WindowSampler(dataset, WindowSpec{8, 1, true}, 0).sample(2);
  EXPECT_EQ(with_actions.size(2), 6);
  EXPECT_THROW(WindowSampler(dataset, WindowSpec{100000, 1, true}, 0), std::invalid_argument);
}

TEST(WindowSampler, PaddedWindowsRunPastTheTrajectoryEndRepeatingItsLastRow) {
  const auto records = smallData();
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  // Longer than every trajectory: only padding lets this window be drawn at all.
  const int horizon = dataset.maxLength() + 5;
  EXPECT_THROW(WindowSampler(dataset, WindowSpec{horizon, 1, false}, 0), std::invalid_argument);
  WindowSpec padded{horizon, 1, false};
  padded.pad_end = 10;
  WindowSampler sampler(dataset, padded, 0);
  int64_t expected = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    // A start s is drawn when the window's first horizon - 10 rows lie in the trajectory.
    expected += std::max<int64_t>(0, dataset.length(i) - (horizon - 10) + 1);
  }
  EXPECT_EQ(sampler.validWindows(), expected);
  // Every window reaches its trajectory's end at least 5 rows before its own: those rows are all
  // the trajectory's last row.
  const auto windows = sampler.sample(32);
  const auto tail = windows.narrow(1, horizon - 6, 6);
  EXPECT_TRUE(torch::equal(tail, windows.narrow(1, horizon - 1, 1).expand_as(tail)));
  EXPECT_FALSE(torch::equal(windows.narrow(1, 0, 1), windows.narrow(1, horizon - 1, 1)));

  padded.pad_end = horizon;
  EXPECT_THROW(WindowSampler(dataset, padded, 0), std::invalid_argument);
  WindowSpec with_actions{horizon, 1, true};
  with_actions.pad_end = 10;
  try {
    [[maybe_unused]] const WindowSampler refused(dataset, with_actions, 0);
    ADD_FAILURE() << "padding windows with actions was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pad_end"), std::string::npos) << e.what();
  }
  // The recipe reader refuses with the sampler's own rule, prefixed by where the field was read.
  const std::string rule = with_actions.validationError();
  EXPECT_NE(rule.find("include_actions"), std::string::npos) << rule;
  try {
    hmd_planner::parseWindowSpec(YAML::Load("{horizon: 8, include_actions: true, pad_end: 2}"),
                                 "recipe.levels[0].window");
    ADD_FAILURE() << "a recipe padding windows with actions was accepted";
  } catch (const hmd_planner::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'pad_end'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), "recipe.levels[0].window: " + rule);
  }
  EXPECT_EQ(hmd_planner::parseWindowSpec(
                YAML::Load("{horizon: 8, include_actions: false, pad_end: 2}"), "recipe")
                .pad_end,
            2);
}

TEST(WindowSampler, StateRestoresTheSameDraws) {
  const auto records = smallData();
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  WindowSampler a(dataset, WindowSpec{4, 1, true}, 11);
  a.sample(10);
  const std::string state = a.rngState();
  const auto next = a.sample(10);
  WindowSampler b(dataset, WindowSpec{4, 1, true}, 0);
  b.setRngState(state);
  EXPECT_TRUE(torch::equal(next, b.sample(10)));
}

TEST(TrajectoryDataset, RejectsMixedDims) {
  auto records = smallData();
  records[1].obs_dim = 2;
  records[1].observations.resize(records[1].rewards.size() * 2);
  EXPECT_THROW(TrajectoryDataset(records, Normalizer::Kind::kLimits), std::invalid_argument);
  EXPECT_THROW(TrajectoryDataset({}, Normalizer::Kind::kLimits), std::invalid_argument);
}

namespace {

hmd_sim::TrajectoryRecord leg(float x0, float y0, int steps, uint64_t id) {
  hmd_sim::TrajectoryRecord r;
  r.scene = "maze2d-umaze";
  r.id = id;
  r.obs_dim = 4;
  r.action_dim = 2;
  for (int t = 0; t < steps; ++t) {
    r.observations.insert(r.observations.end(), {x0 + 0.05F * t, y0, 5.0F, 0.0F});
    r.actions.insert(r.actions.end(), {1.0F, 0.0F});
    r.rewards.push_back(0.0F);
  }
  return r;
}

}  // namespace

TEST(ContinuousJoin, AppendsLegsThatStartWhereThePreviousEnded) {
  // Leg 1 starts one step after leg 0's last state; leg 2 starts elsewhere (a reset).
  std::vector<hmd_sim::TrajectoryRecord> legs{leg(1.0F, 1.0F, 4, 0), leg(1.2F, 1.0F, 3, 1),
                                              leg(3.0F, 3.0F, 5, 2)};
  const auto joined = hmd_planner::joinContinuous(legs, mazeGap(), {0, 1});
  ASSERT_EQ(joined.size(), 2U);
  EXPECT_EQ(joined[0].length(), 7);
  EXPECT_EQ(joined[0].id, 0U);
  EXPECT_EQ(joined[0].actions.size(), 14U);
  EXPECT_FLOAT_EQ(joined[0].observationAt(4)[0], 1.2F);
  EXPECT_FLOAT_EQ(joined[0].observationAt(6)[0], 1.3F);
  EXPECT_EQ(joined[1].length(), 5);
  EXPECT_EQ(hmd_planner::joinContinuous(legs, 0.01, {0, 1}).size(), 3U);  // 0.05 apart: not joined
  EXPECT_THROW(hmd_planner::joinContinuous(legs, -1.0, {0, 1}), std::invalid_argument);
}

TEST(ContinuousJoin, RejoinsTheStandardCollectorsStreams) {
  // The collector runs 8 streams without resets and cuts each at every arrival.
  const auto legs = smallData();
  ASSERT_GT(legs.size(), 8U);
  const auto joined = hmd_planner::joinContinuous(legs, mazeGap(), {0, 1});
  EXPECT_EQ(joined.size(), 8U);
  int64_t before = 0;
  int64_t after = 0;
  for (const auto& r : legs) before += r.length();
  for (const auto& r : joined) after += r.length();
  EXPECT_EQ(after, before);
  const TrajectoryDataset as_recorded(legs, Normalizer::Kind::kLimits);
  const TrajectoryDataset continuous(joined, Normalizer::Kind::kLimits);
  const WindowSpec long_window{28, 15, false};  // 406 steps: longer than every leg, not a stream
  EXPECT_THROW(WindowSampler(as_recorded, long_window, 0), std::invalid_argument);
  EXPECT_GT(WindowSampler(continuous, long_window, 0).validWindows(), 0);
}
