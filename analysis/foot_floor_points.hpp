#pragma once
// The foot's heel and toe floor points (core/anthropometry.hpp's Foot::heel_m, toe_m: foot frame,
// origin at the ankle, x forward, y up with the sole flat) measured on a recording's foot markers,
// by the definition Winter's own foot shape was measured with (data/foot_geometry_winter.csv): at
// foot flat (the heel marker within kFootFlatWithinM of its lowest, and of those samples the
// forefoot marker within it of its lowest), the heel
// (toe-tip) marker projected to the floor, relative to the ankle landmark, turned into the foot
// frame. The floor is the lab's vertical zero, where force plates sit; a foot-flat ankle height
// outside kAnkleHeightRangeM says it is not, and nothing is measured. A clinical forefoot marker
// (the 2nd metatarsal head, the 5th) is not the toe's tip: the toe point then stays the stated
// height's heel-to-toe span ahead of the measured heel. Both legs are pooled (the model has one
// foot shape); each coordinate is the median over the foot-flat frames.
#include <optional>
#include <string>

#include "types.hpp"

namespace og::api {

inline constexpr double kFootFlatWithinM = 0.015;  // as the marker reader finds the sole's zero
inline constexpr double kAnkleHeightMinM = 0.03, kAnkleHeightMaxM = 0.15;

struct FootFloorPoints {
  Vec2 heel_m{0, 0}, toe_m{0, 0};
  bool toe_measured = false;
  double ankle_height_m = 0;
  std::size_t frames = 0;
};

// heel_to_toe_m: the span the toe keeps ahead of the heel when no marker is at the toe's tip.
// nullopt with why_not filled when the markers do not give the points.
std::optional<FootFloorPoints> foot_floor_points(const SagittalCentres& c, double heel_to_toe_m,
                                                 std::string& why_not);

}  // namespace og::api
