#pragma once
// Which of a plate's loaded runs is a foot's stance on it (plate_grf.cpp finds the runs above
// kPlateLoadedN and puts them under a foot): a run too short to be a stance, or lying in the
// foot's swing by the stride's events, is a plate's drift or a brush of the swinging foot, not a
// contact. On C3D-parser's MH trial plate_1 reads 20-62 N for 18 ms and 64 ms while the left foot
// swings over it (its toe-off 0.21 s before): taken as contacts they gave the swinging foot a
// ground force, and the right foot a 4 ms "contact" that read its whole stance beside the plate
// as unloaded (docs/stride_edges.md).
#include <cstddef>
#include <utility>
#include <vector>

#include "core/gait_cycle.hpp"

namespace og::api {

// The shortest loaded run that counts as a stance (s). A walking stance lasts 0.4 s or more (over
// half of a stride, whose period stays above about 0.8 s up to the walk-run transition; even a
// sprinter's running stance lasts about 0.1 s): a run shorter than this is no foot standing on
// the plate. A run cut by the file's first or last frame is not judged by its length.
// The labs' own plate event detection asks for at least five frames above its threshold (50 ms
// at 100 Hz, K-Lab's getMeasuredGaitEvents), which MH's 64 ms drift passes; the swing test
// below is what leaves that one out.
constexpr double kShortestStanceS = 0.1;

// A sample within a microsecond of a contact's or the stride's edge is on it: clocks made from a
// rate stored as a float (a C3D's) put the heel strike's sample that far from the event's time.
constexpr double kPlateClockToleranceS = 1e-6;

// Whether a loaded run from from_s to to_s (the stride's clock: 0 = its right heel strike; it
// may begin in the stride before or end in the next) lies wholly within one of the foot's swings
// by the events, from its toe-off to its next heel strike, so that the foot cannot stand on the
// plate at any of its instants.
bool within_swing(const GaitEvents& events, Side side, double from_s, double to_s);

// The maximal runs of samples 0..n-1 where loaded(i) holds, each as first..last.
template <class Loaded>
std::vector<std::pair<std::size_t, std::size_t>> loaded_sample_runs(std::size_t n, Loaded loaded) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t first = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const bool now = i < n && loaded(i);
    const bool was = i > 0 && loaded(i - 1);
    if (now && !was) first = i;
    if (!now && was) runs.push_back({first, i - 1});
  }
  return runs;
}

// Whether the run first..last of the samples at time_s is shorter than kShortestStanceS; a run
// cut by the samples' first or last is not judged by its length.
bool shorter_than_a_stance(const std::vector<double>& time_s, std::size_t first, std::size_t last);

}  // namespace og::api
