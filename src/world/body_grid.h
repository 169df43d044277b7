#pragma once
// A uniform grid of body centres for the many short-range neighbour queries
// sensors make (several per robot per step; a Bullet broadphase query costs
// several times more). Rebuilt after every step; bodies can also be added
// one at a time (placement).
#include <cstdint>
#include <vector>

#include "world/geometry.h"

namespace swarmsim::world {

class BodyGrid {
 public:
  // `area` bounds where bodies usually are; bodies outside go to edge cells.
  // Cells are at least `cell` wide, wider in huge areas to bound memory.
  void reset(const Box2& area, double cell);
  void clear();
  void insert(std::uint32_t body, const Vec2& centre);

  // Calls f(body) for every body whose centre may lie within `reach` of
  // `centre` (a superset: the caller checks distances).
  template <class F>
  void forEachNear(const Vec2& centre, double reach, F&& f) const {
    const std::size_t x0 = column(centre.x() - reach), x1 = column(centre.x() + reach);
    const std::size_t y0 = row(centre.y() - reach), y1 = row(centre.y() + reach);
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x)
        for (std::uint32_t body : cells_[y * columns_ + x]) f(body);
  }

 private:
  std::size_t column(double x) const;
  std::size_t row(double y) const;

  Vec2 origin_{0, 0};
  double inverse_cell_ = 1;
  std::size_t columns_ = 1, rows_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_{1};  // row-major; keep capacity across steps
};

}  // namespace swarmsim::world
