#include "world/body_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::world {

int BodyGrid::column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x()) * inverse_cell_)), 0, columns_ - 1);
}

int BodyGrid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y()) * inverse_cell_)), 0, rows_ - 1);
}

void BodyGrid::rebuild(const Box2& area, double cell, std::span<const Vec2> centres) {
  origin_ = area.min;
  inverse_cell_ = 1 / cell;
  columns_ = std::max(1, static_cast<int>(std::ceil((area.max.x() - area.min.x()) / cell)));
  rows_ = std::max(1, static_cast<int>(std::ceil((area.max.y() - area.min.y()) / cell)));
  // Counting sort by cell keeps bodies in ascending order within each cell.
  starts_.assign(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
  cell_of_.resize(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    cell_of_[i] = static_cast<std::uint32_t>(row(centres[i].y()) * columns_ + column(centres[i].x()));
    ++starts_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
  bodies_.resize(centres.size());
  std::vector<std::uint32_t> next(starts_.begin(), starts_.end() - 1);
  for (std::size_t i = 0; i < centres.size(); ++i)
    bodies_[next[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace swarmsim::world
