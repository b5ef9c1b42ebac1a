#pragma once
// A series sampled at increasing times (t, x), as recordings and the analysis's outputs hold them.
#include <vector>

namespace og::api {

// Linear interpolation of (t, x) at time q; NaN outside [t.front(), t.back()] or next to a NaN.
double interpolate(const std::vector<double>& t, const std::vector<double>& x, double q);

// The largest change between neighbouring finite samples, per second.
double max_rate_per_s(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace og::api
