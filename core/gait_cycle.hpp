#pragma once
// Gait events, phases and which foot carries the chain (docs/model.md §2-3).
#include <array>
#include <string>
#include <vector>

namespace og {

enum class Side { kRight, kLeft };
inline Side other(Side s) { return s == Side::kRight ? Side::kLeft : Side::kRight; }
inline const char* suffix(Side s) { return s == Side::kRight ? "r" : "l"; }

// Seven segment angle series, in this order everywhere.
enum SegmentId { kTrunk, kThighR, kShankR, kFootR, kThighL, kShankL, kFootL, kSegmentCount };
inline constexpr std::array<const char*, kSegmentCount> kSegmentNames = {
    "trunk", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"};

// Times in s from the right heel strike that starts the cycle (0 % gait cycle).
struct GaitEvents {
  double heel_strike_r_s = 0, toe_off_l_s = 0, heel_strike_l_s = 0, toe_off_r_s = 0;
  double stride_time_s = 0;  // to the next right heel strike
};

// Checks 0 = HS_r < TO_l < HS_l < TO_r < stride; returns an empty string or what is wrong.
std::string check_events(const GaitEvents& e);

enum class PhaseKind { kDoubleSupport, kSingleSupport };

struct Phase {
  PhaseKind kind;
  Side root;  // the foot the chain is rooted at: leading foot in double support, stance foot in
              // single
  double start_s, end_s;
};

// The four phases of the cycle in time order.
std::array<Phase, 4> phases(const GaitEvents& e);
Phase phase_at(const std::array<Phase, 4>& ph, double t_s);  // a copy: safe on a temporary

}  // namespace og
