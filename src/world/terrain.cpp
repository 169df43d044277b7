#include "world/terrain.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::world {

double heightFieldAt(const HeightField& f, const Vec2& p) {
  const double gx = std::clamp((p.x() - f.origin.x()) / f.spacing, 0.0, f.columns - 1.0);
  const double gy = std::clamp((p.y() - f.origin.y()) / f.spacing, 0.0, f.rows - 1.0);
  const int i = std::min(static_cast<int>(gx), f.columns - 2);
  const int j = std::min(static_cast<int>(gy), f.rows - 2);
  const double u = gx - i, v = gy - j;
  auto h = [&](int di, int dj) -> double { return f.heights[(j + dj) * f.columns + i + di]; };
  // Bullet's default split runs from (i, j + 1) to (i + 1, j).
  if (u + v <= 1) return h(0, 0) + u * (h(1, 0) - h(0, 0)) + v * (h(0, 1) - h(0, 0));
  return h(1, 1) + (1 - u) * (h(0, 1) - h(1, 1)) + (1 - v) * (h(1, 0) - h(1, 1));
}

namespace {

double rampAt(const Ramp& r, const Vec2& p) {
  const double t = r.along_x ? (p.x() - r.area.min.x()) / (r.area.max.x() - r.area.min.x())
                             : (p.y() - r.area.min.y()) / (r.area.max.y() - r.area.min.y());
  return r.from + std::clamp(t, 0.0, 1.0) * (r.to - r.from);
}

}  // namespace

double groundHeight(const TerrainDefinition& t, const Vec2& p) {
  double ground = 0;
  for (const Trough& trough : t.troughs)
    if (trough.area.contains(p)) ground = std::min(ground, -trough.depth);
  bool raised = false;
  double top = 0;
  auto raise = [&](double h) {
    top = raised ? std::max(top, h) : h;
    raised = true;
  };
  for (const Step& s : t.steps)
    if (s.area.contains(p)) raise(s.height);
  for (const Ramp& r : t.ramps)
    if (r.area.contains(p)) raise(rampAt(r, p));
  for (const HeightField& f : t.height_fields)
    if (f.bounds().contains(p)) raise(heightFieldAt(f, p));
  return raised ? std::max(top, ground) : ground;
}

double highestGroundNear(const TerrainDefinition& t, const Vec2& p, double radius) {
  double top = groundHeight(t, p);
  for (double ring : {0.5, 1.0})
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * M_PI * k / 16;
      top = std::max(top, groundHeight(t, p + ring * radius * Vec2(std::cos(a), std::sin(a))));
    }
  return top;
}

std::vector<Box2> floorTiles(const Box2& bounds, const std::vector<Trough>& troughs) {
  std::vector<double> xs{bounds.min.x(), bounds.max.x()}, ys{bounds.min.y(), bounds.max.y()};
  for (const Trough& t : troughs) {
    xs.push_back(std::clamp(t.area.min.x(), bounds.min.x(), bounds.max.x()));
    xs.push_back(std::clamp(t.area.max.x(), bounds.min.x(), bounds.max.x()));
    ys.push_back(std::clamp(t.area.min.y(), bounds.min.y(), bounds.max.y()));
    ys.push_back(std::clamp(t.area.max.y(), bounds.min.y(), bounds.max.y()));
  }
  for (auto* v : {&xs, &ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  auto inTrough = [&](const Vec2& c) {
    return std::any_of(troughs.begin(), troughs.end(), [&](const Trough& t) { return t.area.contains(c); });
  };
  // Grid cells between the cuts; each row's floor cells merged into runs.
  std::vector<Box2> tiles;
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    std::size_t i = 0;
    while (i + 1 < xs.size()) {
      if (inTrough({(xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2})) {
        ++i;
        continue;
      }
      std::size_t end = i + 1;
      while (end + 1 < xs.size() && !inTrough({(xs[end] + xs[end + 1]) / 2, (ys[j] + ys[j + 1]) / 2})) ++end;
      tiles.push_back({{xs[i], ys[j]}, {xs[end], ys[j + 1]}});
      i = end;
    }
  }
  return tiles;
}

}  // namespace swarmsim::world
