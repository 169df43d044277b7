#pragma once
// A uniform grid of body centres, rebuilt after every step, for the many
// short-range neighbour queries sensors make (several per robot per step;
// a Bullet broadphase query costs several times more).
#include <cstdint>
#include <span>
#include <vector>

#include "world/geometry.h"

namespace swarmsim::world {

class BodyGrid {
 public:
  // `area` bounds where bodies usually are; bodies outside go to edge cells.
  void rebuild(const Box2& area, double cell, std::span<const Vec2> centres);

  // Calls f(index) for every body whose centre may lie within `reach` of
  // `centre` (a superset: the caller checks distances).
  template <class F>
  void forEachNear(const Vec2& centre, double reach, F&& f) const {
    const int x0 = column(centre.x() - reach), x1 = column(centre.x() + reach);
    const int y0 = row(centre.y() - reach), y1 = row(centre.y() + reach);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const auto cell = static_cast<std::size_t>(y * columns_ + x);
        for (std::uint32_t k = starts_[cell]; k < starts_[cell + 1]; ++k) f(bodies_[k]);
      }
  }

 private:
  int column(double x) const;
  int row(double y) const;

  Vec2 origin_{0, 0};
  double inverse_cell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> starts_;  // per cell, into bodies_; one extra at the end
  std::vector<std::uint32_t> bodies_;  // grouped by cell, ascending within a cell
  std::vector<std::uint32_t> cell_of_;
};

}  // namespace swarmsim::world
