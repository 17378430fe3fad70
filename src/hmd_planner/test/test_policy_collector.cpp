// Locomotion datasets: stored rewards replay from stored states, segments tile their episodes,
// collection is deterministic, and replay buffers become episodes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hmd_planner/rl/policy_collector.h"
#include "hmd_planner/rl/sac_agent.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/episode_segments.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using hmd_sim::TrajectoryRecord;

namespace {

hmd_planner::PolicyCollectConfig smallConfig(const std::string& scene) {
  hmd_planner::PolicyCollectConfig config;
  config.scene = scene;
  config.transitions = 3000;
  config.seed = 4;
  config.threads = 2;
  return config;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every 7th transition: set the stored state, apply the stored action, compare the reward and
// the next stored observation. States and rewards are stored as float32, and MuJoCo's solver
// warm start is not part of the state, so agreement is to float precision.
void expectTransitionsReplay(const std::vector<TrajectoryRecord>& records) {
  auto env = hmd_sim::makeEnv(records.front().scene);
  int checked = 0;
  for (const TrajectoryRecord& r : records) {
    ASSERT_EQ(r.state_dim, env->stateDim());
    for (int t = 0; t + 1 < r.length(); t += 7) {
      env->reset(hmd_sim::ResetRequest{});
      Eigen::VectorXd state(r.state_dim);
      for (int i = 0; i < r.state_dim; ++i) state[i] = r.stateAt(t)[i];
      env->setState(state);
      Eigen::VectorXd action(r.action_dim);
      for (int i = 0; i < r.action_dim; ++i) {
        action[i] = r.actions[static_cast<size_t>(t * r.action_dim + i)];
      }
      const auto result = env->step(action);
      EXPECT_NEAR(result.reward, r.rewards[static_cast<size_t>(t)], 2e-3)
          << "trajectory " << r.id << " step " << t;
      for (int i = 0; i < r.obs_dim; ++i) {
        ASSERT_NEAR(result.observation[i], r.observationAt(t + 1)[i], 2e-3)
            << "trajectory " << r.id << " step " << t << " dim " << i;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace

TEST(PolicyCollector, RandomEpisodesReplayFromTheirStoredStates) {
  for (const char* scene : {"hopper", "walker2d"}) {
    const auto records = hmd_planner::collectPolicyEpisodes(smallConfig(scene));
    int64_t steps = 0;
    for (const auto& r : records) {
      steps += r.length();
      EXPECT_EQ(r.source, hmd_sim::TrajectorySource::kEpisode);
      EXPECT_FALSE(r.terminated && r.truncated);
    }
    EXPECT_EQ(steps, 3000) << scene;
    // Random walkers fall: every episode but the cut last one terminated.
    for (size_t i = 0; i + 1 < records.size(); ++i) EXPECT_TRUE(records[i].terminated) << i;
    EXPECT_FALSE(records.back().terminated || records.back().truncated);
    expectTransitionsReplay(records);
  }
}

TEST(PolicyCollector, AnActorsEpisodesReplayAndTheSameSeedGivesTheSameBag) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmd_collect_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  hmd_planner::SacAgent agent(11, 3, {}, 9);
  agent.saveActor((dir / "actor.pt").string());
  auto config = smallConfig("hopper");
  config.actor_file = (dir / "actor.pt").string();
  const auto records = hmd_planner::collectPolicyEpisodes(config);
  expectTransitionsReplay(records);
  hmd_sim::writeDatasetBag((dir / "a.bag").string(), records);
  config.threads = 1;
  hmd_sim::writeDatasetBag((dir / "b.bag").string(), hmd_planner::collectPolicyEpisodes(config));
  EXPECT_EQ(readBytes(dir / "a.bag"), readBytes(dir / "b.bag"));
  config.seed += 1;
  hmd_sim::writeDatasetBag((dir / "c.bag").string(), hmd_planner::collectPolicyEpisodes(config));
  EXPECT_NE(readBytes(dir / "a.bag"), readBytes(dir / "c.bag"));
  config.actor_file = (dir / "missing.pt").string();
  EXPECT_ANY_THROW(hmd_planner::collectPolicyEpisodes(config));
  config.scene = "maze2d-umaze";
  EXPECT_THROW(hmd_planner::collectPolicyEpisodes(config), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(EpisodeSegments, TileEachEpisodeInTensWithoutOverlapAndKeepOnlyEndingFlags) {
  auto config = smallConfig("walker2d");
  config.transitions = 2000;
  const auto episodes = hmd_planner::collectPolicyEpisodes(config);
  const auto segments = hmd_sim::splitIntoSegments(episodes, 10);
  size_t expected = 0;
  for (const auto& e : episodes) expected += static_cast<size_t>(e.length() / 10);
  ASSERT_EQ(segments.size(), expected);
  for (size_t k = 0; k < segments.size(); ++k) {
    const TrajectoryRecord& s = segments[k];
    ASSERT_EQ(s.length(), 10);
    EXPECT_EQ(s.id, k);
    EXPECT_EQ(s.source, hmd_sim::TrajectorySource::kSegment);
    const TrajectoryRecord& parent = episodes[s.episode_id];
    EXPECT_EQ(s.episode_offset % 10, 0U);
    ASSERT_LE(s.episode_offset + 10, static_cast<uint32_t>(parent.length()));
    for (int t = 0; t < 10; ++t) {
      for (int i = 0; i < s.state_dim; ++i) {
        ASSERT_EQ(s.stateAt(t)[i], parent.stateAt(static_cast<int>(s.episode_offset) + t)[i]);
      }
      ASSERT_EQ(s.rewards[static_cast<size_t>(t)],
                parent.rewards[static_cast<size_t>(s.episode_offset) + static_cast<size_t>(t)]);
    }
    const bool last = s.episode_offset + 10 == static_cast<uint32_t>(parent.length());
    EXPECT_EQ(s.terminated, last && parent.terminated);
    EXPECT_EQ(s.truncated, last && parent.truncated);
    // Consecutive segments of one episode are contiguous.
    if (k > 0 && segments[k - 1].episode_id == s.episode_id) {
      EXPECT_EQ(segments[k - 1].episode_offset + 10, s.episode_offset);
    }
  }
  EXPECT_THROW(hmd_sim::splitIntoSegments(episodes, 0), std::invalid_argument);
}

TEST(PolicyCollector, AReplayBufferBecomesItsEpisodes) {
  hmd_planner::ReplayBuffer buffer(100, 1, 1, 1);
  for (int i = 0; i < 12; ++i) {
    const float v = static_cast<float>(i);
    buffer.add(&v, &v, v, &v, &v, i == 3, i == 7);
  }
  const auto episodes = hmd_planner::episodesFromReplayBuffer(buffer, 10, "hopper", 0);
  ASSERT_EQ(episodes.size(), 3U);
  EXPECT_EQ(episodes[0].length(), 4);
  EXPECT_TRUE(episodes[0].terminated);
  EXPECT_EQ(episodes[1].length(), 4);
  EXPECT_TRUE(episodes[1].truncated);
  EXPECT_EQ(episodes[2].length(), 2);  // cut at the requested prefix
  EXPECT_EQ(episodes[2].states.back(), 9.0F);
  EXPECT_THROW(hmd_planner::episodesFromReplayBuffer(buffer, 13, "hopper", 0),
               std::invalid_argument);
}
