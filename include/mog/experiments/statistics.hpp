#pragma once
// Summary statistics of experiment samples.

#include <span>

namespace mog::experiments {

struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double median = 0.0;
  double ci95 = 0.0;  ///< half-width of the 95 % confidence interval of the mean (normal approximation)
  double min = 0.0;
  double max = 0.0;
};

/// part / whole, 0 when whole is 0.
double share(std::size_t part, std::size_t whole);

/// Summary of the samples; all zero when there are none.
Summary summarize(std::span<const double> samples);

}  // namespace mog::experiments
