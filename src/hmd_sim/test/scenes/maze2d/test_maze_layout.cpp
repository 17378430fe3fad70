#include <gtest/gtest.h>

#include "hmd_sim/scenes/maze2d/maze2d_spec.h"
#include "hmd_sim/scenes/maze2d/maze_layout.h"

using hmd_sim::Cell;
using hmd_sim::MazeLayout;

namespace {

int longestShortestPath(const MazeLayout& layout) {
  int best = 0;
  for (const Cell& cell : layout.freeCells()) {
    for (int d : layout.distancesFrom(cell)) best = std::max(best, d);
  }
  return best;
}

}  // namespace

TEST(CellConvention, CellCentresAndEdges) {
  EXPECT_EQ(hmd_sim::cellAt(3.0, 4.0), (Cell{3, 4}));
  EXPECT_EQ(hmd_sim::cellAt(3.49, 4.49), (Cell{3, 4}));
  EXPECT_EQ(hmd_sim::cellAt(3.5, 4.5), (Cell{4, 5}));
  EXPECT_EQ(hmd_sim::cellAt(-0.2, 0.2), (Cell{0, 0}));
  EXPECT_EQ(hmd_sim::cellCenter({2, 7}), Eigen::Vector2d(2.0, 7.0));
}

TEST(MazeLayout, RejectsMalformedRows) {
  EXPECT_THROW(MazeLayout::fromRows({"###", "#G", "###"}), std::invalid_argument);
  EXPECT_THROW(MazeLayout::fromRows({"###", "#X#", "###"}), std::invalid_argument);
  EXPECT_THROW(MazeLayout::fromRows({"###", "#OO", "###"}), std::invalid_argument);
  EXPECT_THROW(MazeLayout::fromRows({"###", "#O#", "###"}), std::invalid_argument);
  try {
    MazeLayout::fromRows({"####", "#GX#", "####"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(1, 2)"), std::string::npos) << e.what();
  }
}

TEST(MazeLayout, DistancesAndPaths) {
  const MazeLayout layout = MazeLayout::fromRows({"#####", "#GOO#", "###O#", "#OOO#", "#####"});
  EXPECT_EQ(layout.freeCells().size(), 7U);
  EXPECT_EQ(layout.goalCell(), (Cell{1, 1}));
  const auto path = layout.shortestPath({3, 1}, {1, 1});
  ASSERT_EQ(path.size(), 7U);
  for (size_t i = 1; i < path.size(); ++i) {
    EXPECT_EQ(std::abs(path[i].row - path[i - 1].row) + std::abs(path[i].col - path[i - 1].col), 1);
    EXPECT_TRUE(layout.isFree(path[i]));
  }
  EXPECT_TRUE(layout.shortestPath({0, 0}, {1, 1}).empty());
  EXPECT_DOUBLE_EQ(layout.clearance({1.0, 1.0}), 0.5);
  EXPECT_DOUBLE_EQ(layout.clearance({0.0, 0.0}), 0.0);
}

TEST(SceneFiles, EveryShippedSceneLoadsAndIsConnected) {
  const auto scenes = hmd_sim::maze2dScenes();
  for (const char* expected :
       {"maze2d-umaze", "maze2d-medium", "maze2d-large", "maze2d-giant", "maze2d-xxlarge"}) {
    EXPECT_NE(std::find(scenes.begin(), scenes.end(), expected), scenes.end()) << expected;
  }
  for (const auto& name : scenes) {
    const hmd_sim::Maze2dSpec spec = hmd_sim::loadMaze2dSpec(name);
    const auto dist = spec.layout.distancesFrom(spec.layout.goalCell());
    for (size_t i = 0; i < dist.size(); ++i) {
      EXPECT_GE(dist[i], 0) << name << ": cell " << hmd_sim::toString(spec.layout.freeCells()[i])
                            << " is unreachable";
    }
    EXPECT_GT(spec.reference.max, spec.reference.min) << name;
  }
}

TEST(SceneFiles, SizesMatchTheirSources) {
  const auto large = hmd_sim::loadMaze2dSpec("maze2d-large");
  EXPECT_EQ(large.layout.rows(), 9);
  EXPECT_EQ(large.layout.cols(), 12);
  EXPECT_EQ(large.layout.goalCell(), (Cell{7, 9}));
  EXPECT_DOUBLE_EQ(large.reference.min, 6.7);
  EXPECT_DOUBLE_EQ(large.reference.max, 273.99);
  const auto giant = hmd_sim::loadMaze2dSpec("maze2d-giant");
  EXPECT_EQ(giant.layout.rows(), 12);
  EXPECT_EQ(giant.layout.cols(), 16);
  const auto xxlarge = hmd_sim::loadMaze2dSpec("maze2d-xxlarge");
  EXPECT_EQ(xxlarge.layout.rows() * xxlarge.layout.cols(),
            4 * large.layout.rows() * large.layout.cols());
  // Long corridors: about twice Large's longest shortest path (19 cells).
  EXPECT_GE(longestShortestPath(xxlarge.layout), 38);
}

TEST(SceneFiles, UnknownSceneListsTheKnownOnes) {
  try {
    hmd_sim::loadMaze2dSpec("maze2d-huge");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("maze2d-huge"), std::string::npos);
    EXPECT_NE(what.find("maze2d-large"), std::string::npos);
  }
}
