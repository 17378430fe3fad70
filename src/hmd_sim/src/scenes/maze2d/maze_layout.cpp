#include "hmd_sim/scenes/maze2d/maze_layout.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace hmd_sim {
namespace {

// Row-major slot of a cell inside a map `cols` wide.
size_t slot(const Cell& cell, int cols) {
  return static_cast<size_t>(cell.row) * static_cast<size_t>(cols) + static_cast<size_t>(cell.col);
}

}  // namespace

std::string toString(const Cell& cell) {
  return "(" + std::to_string(cell.row) + ", " + std::to_string(cell.col) + ")";
}

Cell cellAt(double x, double y) {
  return {static_cast<int>(std::floor(x + 0.5)), static_cast<int>(std::floor(y + 0.5))};
}

Eigen::Vector2d cellCenter(const Cell& cell) { return {cell.row, cell.col}; }

MazeLayout MazeLayout::fromRows(const std::vector<std::string>& rows) {
  if (rows.size() < 3) {
    throw std::invalid_argument("layout: expected at least 3 rows, got " +
                                std::to_string(rows.size()));
  }
  MazeLayout layout;
  layout.rows_ = static_cast<int>(rows.size());
  layout.cols_ = static_cast<int>(rows.front().size());
  layout.text_ = rows;
  // The slot just past the last row is the number of cells.
  layout.free_index_.assign(slot({layout.rows_, 0}, layout.cols_), -1);
  int goals = 0;
  for (int r = 0; r < layout.rows_; ++r) {
    const std::string& row = rows[static_cast<size_t>(r)];
    if (static_cast<int>(row.size()) != layout.cols_) {
      throw std::invalid_argument("layout: row " + std::to_string(r) + " has " +
                                  std::to_string(row.size()) + " columns, expected " +
                                  std::to_string(layout.cols_));
    }
    for (int c = 0; c < layout.cols_; ++c) {
      const char ch = row[static_cast<size_t>(c)];
      if (ch != '#' && ch != 'O' && ch != 'G') {
        throw std::invalid_argument("layout: cell " + toString({r, c}) + " is '" +
                                    std::string(1, ch) + "', expected '#', 'O' or 'G'");
      }
      const bool border = r == 0 || c == 0 || r == layout.rows_ - 1 || c == layout.cols_ - 1;
      if (border && ch != '#') {
        throw std::invalid_argument("layout: border cell " + toString({r, c}) +
                                    " must be a wall '#'");
      }
      if (ch == '#') continue;
      layout.free_index_[slot({r, c}, layout.cols_)] = static_cast<int>(layout.free_cells_.size());
      layout.free_cells_.push_back({r, c});
      if (ch == 'G') {
        layout.goal_ = {r, c};
        ++goals;
      }
    }
  }
  if (goals != 1) {
    throw std::invalid_argument("layout: expected exactly one goal cell 'G', found " +
                                std::to_string(goals));
  }
  return layout;
}

bool MazeLayout::contains(const Cell& cell) const {
  return cell.row >= 0 && cell.col >= 0 && cell.row < rows_ && cell.col < cols_;
}

bool MazeLayout::isWall(const Cell& cell) const { return freeIndex(cell) < 0; }

int MazeLayout::freeIndex(const Cell& cell) const {
  if (!contains(cell)) return -1;
  return free_index_[slot(cell, cols_)];
}

std::vector<int> MazeLayout::distancesFrom(const Cell& from) const {
  std::vector<int> dist(free_cells_.size(), -1);
  const int start = freeIndex(from);
  if (start < 0) return dist;
  std::deque<Cell> queue{from};
  dist[static_cast<size_t>(start)] = 0;
  static constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!queue.empty()) {
    const Cell cell = queue.front();
    queue.pop_front();
    const int d = dist[static_cast<size_t>(freeIndex(cell))];
    for (const auto& step : kSteps) {
      const Cell next{cell.row + step[0], cell.col + step[1]};
      const int index = freeIndex(next);
      if (index < 0 || dist[static_cast<size_t>(index)] >= 0) continue;
      dist[static_cast<size_t>(index)] = d + 1;
      queue.push_back(next);
    }
  }
  return dist;
}

std::vector<Cell> MazeLayout::shortestPath(const Cell& from, const Cell& to) const {
  // Walk downhill on the distance field from the goal, so the path is a shortest one.
  const std::vector<int> dist = distancesFrom(to);
  const int start = freeIndex(from);
  if (start < 0 || freeIndex(to) < 0 || dist[static_cast<size_t>(start)] < 0) return {};
  std::vector<Cell> path{from};
  static constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  Cell cell = from;
  while (cell != to) {
    const int d = dist[static_cast<size_t>(freeIndex(cell))];
    for (const auto& step : kSteps) {
      const Cell next{cell.row + step[0], cell.col + step[1]};
      const int index = freeIndex(next);
      if (index >= 0 && dist[static_cast<size_t>(index)] == d - 1) {
        cell = next;
        break;
      }
    }
    path.push_back(cell);
  }
  return path;
}

double MazeLayout::clearance(const Eigen::Vector2d& xy) const {
  const Cell centre = cellAt(xy.x(), xy.y());
  if (isWall(centre)) return 0.0;
  // Walls farther than one cell away cannot be nearer than the neighbours' walls.
  double best = std::numeric_limits<double>::infinity();
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const Cell cell{centre.row + dr, centre.col + dc};
      if (!isWall(cell)) continue;
      const double dx = std::max(0.0, std::abs(xy.x() - cell.row) - 0.5);
      const double dy = std::max(0.0, std::abs(xy.y() - cell.col) - 0.5);
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace hmd_sim
