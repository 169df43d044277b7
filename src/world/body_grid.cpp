#include "world/body_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::world {

namespace {
constexpr double kMaxCellsPerSide = 4096;

// floor((v - origin) * inverse), clamped to [0, count - 1]; NaN goes to 0.
std::size_t index(double v, double origin, double inverse, std::size_t count) {
  const double i = std::floor((v - origin) * inverse);
  if (!(i > 0)) return 0;
  return i >= static_cast<double>(count - 1) ? count - 1 : static_cast<std::size_t>(i);
}
}  // namespace

std::size_t BodyGrid::column(double x) const { return index(x, origin_.x(), inverse_cell_, columns_); }
std::size_t BodyGrid::row(double y) const { return index(y, origin_.y(), inverse_cell_, rows_); }

void BodyGrid::reset(const Box2& area, double cell) {
  const Vec2 extent = (area.max - area.min).cwiseMax(Vec2(cell, cell));
  cell = std::max(cell, extent.maxCoeff() / kMaxCellsPerSide);
  origin_ = area.min;
  inverse_cell_ = 1 / cell;
  columns_ = static_cast<std::size_t>(std::ceil(extent.x() / cell));
  rows_ = static_cast<std::size_t>(std::ceil(extent.y() / cell));
  cells_.assign(columns_ * rows_, {});
}

void BodyGrid::clear() {
  for (auto& c : cells_) c.clear();
}

void BodyGrid::insert(std::uint32_t body, const Vec2& centre) {
  cells_[row(centre.y()) * columns_ + column(centre.x())].push_back(body);
}

}  // namespace swarmsim::world
