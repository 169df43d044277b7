#include "scenario/regions.h"

#include <cmath>
#include <numbers>

namespace swarmsim::scenario {

using world::Box2;
using world::Polygon;
using world::Vec2;

namespace {

// The part of `points` where side * (x - bound) >= 0: one Sutherland-Hodgman
// pass against a vertical line.
std::vector<Vec2> clipHalfPlane(const std::vector<Vec2>& points, double bound, double side) {
  const auto inside = [&](const Vec2& p) { return side * (p.x() - bound) >= 0; };
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& from = points[(i + points.size() - 1) % points.size()];
    const Vec2& to = points[i];
    if (inside(from) != inside(to)) {
      const double t = (bound - from.x()) / (to.x() - from.x());
      out.emplace_back(bound, from.y() + t * (to.y() - from.y()));
    }
    if (inside(to)) out.push_back(to);
  }
  return out;
}

// A vertex on the clip line comes out twice; the copies would make the
// polygon fail the simplicity test.
std::vector<Vec2> withoutRepeats(const std::vector<Vec2>& points) {
  constexpr double kSame = 1e-12;  // m
  std::vector<Vec2> out;
  for (const auto& p : points)
    if (out.empty() || (p - out.back()).norm() > kSame) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= kSame) out.pop_back();
  return out;
}

// A stripe's [x_from, x_to]; nullopt after an error.
std::optional<Vec2> readStripeRange(Reader& r, const Field& f) {
  Vec2 x{0, 0};
  if (!r.read(f, x)) return std::nullopt;
  if (!(x[0] < x[1])) {
    r.error(f, "x_from must be below x_to, got [" + formatNumber(x[0]) + ", " +
                   formatNumber(x[1]) + "]");
    return std::nullopt;
  }
  return x;
}

std::optional<Polygon> readStripe(Reader& r, const Field& f, const Polygon& arena) {
  const auto x = readStripeRange(r, f);
  if (!x || arena.points.empty()) return std::nullopt;
  const Polygon stripe = clipStripe(arena, x->x(), x->y());
  if (stripe.points.size() < 3 || stripe.area() <= 0) {
    const auto box = arena.bounds();
    r.error(f, "the stripe does not overlap the arena, which spans x from " +
                   formatNumber(box.min.x()) + " to " + formatNumber(box.max.x()));
    return std::nullopt;
  }
  if (!stripe.isSimple()) {
    r.error(f, "the stripe cuts the arena into separate pieces; use a polygon");
    return std::nullopt;
  }
  return stripe;
}

std::optional<Box2> readRectangle(Reader& r, const Field& f) {
  if (!r.map(f, {"min", "max"}, {"min", "max"})) return std::nullopt;
  Box2 box;
  const bool has_min = r.read(f["min"], box.min);
  const bool has_max = r.read(f["max"], box.max);
  if (!has_min || !has_max) return std::nullopt;
  if (!(box.min.array() < box.max.array()).all()) {
    r.error(f, "min must be below max in both x and y");
    return std::nullopt;
  }
  return box;
}

// A circle as a polygon of this many sides: its area within 0.3 % of the
// circle's.
constexpr int kCircleSides = 48;

std::optional<Polygon> readCircle(Reader& r, const Field& f) {
  if (!r.map(f, {"centre", "radius"}, {"centre", "radius"})) return std::nullopt;
  Vec2 centre{0, 0};
  double radius = 0;
  const bool has_centre = r.read(f["centre"], centre);
  if (!r.read(f["radius"], radius, {0, 1e6}) || !has_centre) return std::nullopt;
  if (!(radius > 0)) {
    r.error(f["radius"], "must be above 0");
    return std::nullopt;
  }
  Polygon circle;
  for (int k = 0; k < kCircleSides; ++k) {
    const double a = 2 * std::numbers::pi * k / kCircleSides;
    circle.points.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return circle;
}

}  // namespace

const Keys& regionKeys() {
  static const Keys keys{"stripe", "rectangle", "circle", "polygon"};
  return keys;
}

std::optional<Polygon> readRegion(Reader& r, const Field& f, const Polygon& arena) {
  const auto shape = r.oneOf(f, regionKeys());
  if (!shape) return std::nullopt;
  if (*shape == "stripe") return readStripe(r, f["stripe"], arena);
  if (*shape == "rectangle") {
    const auto box = readRectangle(r, f["rectangle"]);
    if (!box) return std::nullopt;
    return Polygon::rectangle(box->min, box->max);
  }
  if (*shape == "circle") return readCircle(r, f["circle"]);
  return readPolygon(r, f["polygon"]);
}

std::optional<Box2> readBox(Reader& r, const Field& f, const Polygon& arena) {
  const auto shape = r.oneOf(f, {"stripe", "rectangle"});
  if (!shape) return std::nullopt;
  if (*shape == "rectangle") return readRectangle(r, f["rectangle"]);
  const auto x = readStripeRange(r, f["stripe"]);
  if (!x || arena.points.empty()) return std::nullopt;
  const Box2 bounds = arena.bounds();
  return Box2{{x->x(), bounds.min.y()}, {x->y(), bounds.max.y()}};
}

bool overlapsArena(Reader& r, const Field& f, const Box2& area, const Polygon& arena) {
  if (arena.points.empty()) return false;  // reported with the arena
  const Box2 b = arena.bounds();
  if (area.min.x() < b.max.x() && b.min.x() < area.max.x() && area.min.y() < b.max.y() &&
      b.min.y() < area.max.y())
    return true;
  r.error(f, "the area does not overlap the arena, which spans " + extentText(b));
  return false;
}

std::string extentText(const Box2& box) {
  return "x from " + formatNumber(box.min.x()) + " to " + formatNumber(box.max.x()) + " and y from " +
         formatNumber(box.min.y()) + " to " + formatNumber(box.max.y());
}

std::optional<Polygon> readPolygon(Reader& r, const Field& f) {
  if (!r.list(f)) return std::nullopt;
  const auto items = f.items();
  if (items.size() < 3) {
    r.error(f, "a polygon needs at least 3 points, got " + std::to_string(items.size()));
    return std::nullopt;
  }
  Polygon polygon{std::vector<Vec2>(items.size(), Vec2::Zero())};
  bool ok = true;
  for (std::size_t i = 0; i < items.size(); ++i) ok = r.read(items[i], polygon.points[i]) && ok;
  if (!ok) return std::nullopt;
  if (!polygon.isSimple()) {
    r.error(f, "the polygon is not simple: its edges cross or touch, or it has no area");
    return std::nullopt;
  }
  return polygon;
}

Polygon clipStripe(const Polygon& outline, double x_from, double x_to) {
  const auto right_of_from = clipHalfPlane(outline.points, x_from, +1);
  return Polygon{withoutRepeats(clipHalfPlane(right_of_from, x_to, -1))};
}

}  // namespace swarmsim::scenario
