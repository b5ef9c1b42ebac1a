#include "gap_fill.hpp"

#include <cmath>

namespace og::api {
namespace {

template <std::size_t N>
bool present(const std::array<double, N>& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// Lagrange's polynomial through the (frame, value) pairs at frame t.
double through(const std::vector<double>& frames, const std::vector<double>& values, double t) {
  double sum = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    double w = 1;
    for (std::size_t j = 0; j < frames.size(); ++j)
      if (j != i) w *= (t - frames[j]) / (frames[i] - frames[j]);
    sum += w * values[i];
  }
  return sum;
}

// Fills frames [first, first + n) from the recorded frames around them: two on each side where
// the recording has them (a cubic), else one (a line).
template <std::size_t N>
void fill(std::vector<std::array<double, N>>& path, std::size_t first, std::size_t n) {
  const std::size_t before = first - 1, after = first + n;
  std::vector<std::size_t> known = {before, after};
  if (before >= 1 && present(path[before - 1]) && after + 1 < path.size() &&
      present(path[after + 1]))
    known = {before - 1, before, after, after + 1};
  std::vector<double> frames;
  for (std::size_t k : known) frames.push_back(static_cast<double>(k));
  for (std::size_t c = 0; c < N; ++c) {
    std::vector<double> values;
    for (std::size_t k : known) values.push_back(path[k][c]);
    for (std::size_t i = first; i < after; ++i)
      path[i][c] = through(frames, values, static_cast<double>(i));
  }
}

}  // namespace

template <std::size_t N>
std::vector<MarkerGap> fill_short_gaps(std::vector<std::array<double, N>>& path,
                                       std::size_t max_frames) {
  std::vector<MarkerGap> gaps;
  for (std::size_t i = 0; i < path.size();) {
    if (present(path[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < path.size() && !present(path[end])) ++end;
    MarkerGap g{i, end - i, false};
    if (i > 0 && end < path.size() && g.frames <= max_frames) {
      fill(path, i, g.frames);
      g.filled = true;
    }
    gaps.push_back(g);
    i = end;
  }
  return gaps;
}

template std::vector<MarkerGap> fill_short_gaps<2>(std::vector<std::array<double, 2>>&,
                                                   std::size_t);
template std::vector<MarkerGap> fill_short_gaps<3>(std::vector<std::array<double, 3>>&,
                                                   std::size_t);

}  // namespace og::api
