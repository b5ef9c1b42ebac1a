#pragma once
// Short gaps in a marker's path filled as the labs' software fills them (Vicon Nexus' and
// Qualisys' spline fill): within a gap of at most `max_frames` frames, a cubic through the two
// recorded frames either side (one side with a single frame: the straight line). Longer gaps, and
// those at the start or end of the recording (nothing on one side), are left as they are and
// reported, for the caller to refuse or trim.
#include <array>
#include <cstddef>
#include <vector>

namespace og::api {

inline constexpr std::size_t kMaxFilledGapFrames = 10;

struct MarkerGap {
  std::size_t first = 0, frames = 0;  // 0-based frame of its first missing sample, its length
  bool filled = false;
};

// path[i]: a position (any number of coordinates); a frame is missing where any coordinate is
// not finite. Returns every gap, in frame order; the filled ones are filled in `path`.
template <std::size_t N>
std::vector<MarkerGap> fill_short_gaps(std::vector<std::array<double, N>>& path,
                                       std::size_t max_frames = kMaxFilledGapFrames);

}  // namespace og::api
