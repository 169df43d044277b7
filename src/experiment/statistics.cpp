#include "experiment/statistics.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace swarmsim::experiment {

double studentQuantile(double p, double dof) {
  // Boost's quantile is within an ulp or two (the bisection on our own
  // incomplete beta it replaced was 2e-13 off, and 4.5 times slower).
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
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
