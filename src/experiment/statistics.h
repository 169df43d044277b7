#pragma once
// Summary statistics of repeated runs: mean, sample standard deviation and
// the 95 % confidence interval on the mean from Student's t distribution.
#include <vector>

namespace swarmsim::experiment {

struct Summary {
  long count = 0;
  double mean = 0;
  double sd = 0;         // sample standard deviation (n - 1); 0 for one value
  double ci95 = 0;       // half-width: mean +- ci95 holds the mean with 95 % confidence
};

Summary summarise(const std::vector<double>& values);

// The p-quantile of Student's t distribution with `dof` degrees of freedom
// (p in (0, 1), dof >= 1).
double studentQuantile(double p, double dof);

}  // namespace swarmsim::experiment
