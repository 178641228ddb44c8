// Order statistics of measured samples, one definition for every report and benchmark.
#pragma once

#include <utility>
#include <vector>

namespace htamp {

// The q-quantile (0..1) by linear interpolation between order statistics; 0 for no values.
double quantile(std::vector<double> values, double q);
inline double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }

}  // namespace htamp
