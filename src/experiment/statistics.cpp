#include "experiment/statistics.h"

#include <cmath>
#include <limits>

namespace swarmsim::experiment {

namespace {

// Continued fraction of the regularised incomplete beta function (modified
// Lentz), converging for x < (a + 1) / (a + b + 2).
double betaFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + aa * d;
    c = 1 + aa / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + aa * d;
    c = 1 + aa / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return h;
}

double incompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * betaFraction(a, b, x) / a;
  return 1 - front * betaFraction(b, a, 1 - x) / b;
}

// P(T <= t) for t >= 0.
double studentCdf(double t, double dof) {
  return 1 - 0.5 * incompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
}

}  // namespace

double studentQuantile(double p, double dof) {
  if (p == 0.5) return 0;
  if (p < 0.5) return -studentQuantile(1 - p, dof);
  double lo = 0, hi = 1;
  while (studentCdf(hi, dof) < p && hi < 1e12) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = (lo + hi) / 2;
    (studentCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

Summary summarise(const std::vector<double>& values) {
  Summary s;
  s.count = static_cast<long>(values.size());
  if (values.empty()) return s;
  double sum = 0;
  for (const double v : values) sum += v;
  s.mean = sum / s.count;
  if (s.count < 2) return s;
  double squares = 0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / (s.count - 1));
  s.ci95 = studentQuantile(0.975, s.count - 1) * s.sd / std::sqrt(static_cast<double>(s.count));
  return s;
}

}  // namespace swarmsim::experiment
