#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hmd_sim {

//! A grid cell: row index (x direction) and column index (y direction).
struct Cell {
  int row = 0;
  int col = 0;
  bool operator==(const Cell& other) const { return row == other.row && col == other.col; }
  bool operator!=(const Cell& other) const { return !(*this == other); }
};

std::string toString(const Cell& cell);

//! The one cell <-> world convention of the whole suite: cell (r, c) is the unit square
//! x in [r - 0.5, r + 0.5), y in [c - 0.5, c + 0.5), centred on (r, c). Observations, goals,
//! walls in MuJoCo, rviz markers and plots all use it.
Cell cellAt(double x, double y);
Eigen::Vector2d cellCenter(const Cell& cell);

//! A Maze2D grid: '#' wall, 'O' free, 'G' free cell holding the default goal.
class MazeLayout {
 public:
  //! Parses and validates rows; throws std::invalid_argument naming the row and column at fault.
  static MazeLayout fromRows(const std::vector<std::string>& rows);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  const std::vector<std::string>& text() const { return text_; }

  bool contains(const Cell& cell) const;
  bool isWall(const Cell& cell) const;  //!< Cells outside the grid count as walls.
  bool isFree(const Cell& cell) const { return !isWall(cell); }
  Cell goalCell() const { return goal_; }

  const std::vector<Cell>& freeCells() const { return free_cells_; }
  //! Index of a free cell in freeCells(), or -1 for a wall or an outside cell.
  int freeIndex(const Cell& cell) const;

  //! Breadth-first distances in cells from `from` to every free cell (indexed like freeCells()),
  //! -1 where unreachable.
  std::vector<int> distancesFrom(const Cell& from) const;
  //! Shortest 4-connected path of cells from `from` to `to`, both included; empty if unreachable.
  std::vector<Cell> shortestPath(const Cell& from, const Cell& to) const;

  //! Distance from a point to the nearest wall box (0 inside a wall).
  double clearance(const Eigen::Vector2d& xy) const;

  //! Bounds of the map in world coordinates (the outer edges of the outer cells).
  Eigen::Vector2d lowerBound() const { return {-0.5, -0.5}; }
  Eigen::Vector2d upperBound() const { return {rows_ - 0.5, cols_ - 0.5}; }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<std::string> text_;
  std::vector<int> free_index_;
  std::vector<Cell> free_cells_;
  Cell goal_;
};

}  // namespace hmd_sim
