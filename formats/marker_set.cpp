#include "marker_set.hpp"

#include <array>

namespace og::api {
namespace {

// landmark, right-side names, left-side names: Winter | gait2392 | Plug-in Gait (and common
// additions to it: RGT/LGT trochanters, RFIB/LFIB fibula heads, RSHO/LSHO shoulders or C7 for the
// trunk) | C-Motion's (RGRT, RLFC, RLMA, RCAL) | Qualisys CAST (R_FTC, R_FLE, R_FAL, R_FCC, R_FM5).
struct Row {
  Landmark landmark;
  std::vector<std::string> right, left;
};

const std::array<Row, kLandmarkCount>& table() {
  static const std::array<Row, kLandmarkCount> rows = {{
      {Landmark::kTrunkTop,
       {"rib", "r_rib", "R.Shoulder", "R.Acromium", "RSHO", "C7", "CV7", "R_SAJ"},
       {"l_rib", "L.Shoulder", "L.Acromium", "LSHO", "L_SAJ"}},
      {Landmark::kHip,
       {"hip", "r_hip", "R.Trochanter", "R.GreaterTrochanter", "RGT", "RGRT", "R_FTC"},
       {"l_hip", "L.Trochanter", "L.GreaterTrochanter", "LGT", "LGRT", "L_FTC"}},
      {Landmark::kKnee,
       {"knee", "r_knee", "R.Knee.Lat", "R.Knee", "RKNE", "RLFC", "R_FLE"},
       {"l_knee", "L.Knee.Lat", "L.Knee", "LKNE", "LLFC", "L_FLE"}},
      {Landmark::kShankTop,
       {"fibula", "r_fibula", "R.Fibula", "RFIB"},
       {"l_fibula", "L.Fibula", "LFIB"}},
      {Landmark::kAnkle,
       {"ankle", "r_ankle", "R.Ankle.Lat", "R.Ankle", "RANK", "RLMA", "R_FAL"},
       {"l_ankle", "L.Ankle.Lat", "L.Ankle", "LANK", "LLMA", "L_FAL"}},
      {Landmark::kHeel,
       {"heel", "r_heel", "R.Heel", "RHEE", "RCAL", "R_FCC"},
       {"l_heel", "L.Heel", "LHEE", "LCAL", "L_FCC"}},
      {Landmark::kForefoot,
       {"mt5", "r_mt5", "toe", "r_toe", "R.Midfoot.Lat", "R.Toe.Tip", "R.Toe", "RMT5", "RTOE",
        "R.TO", "R_FM5"},
       {"l_mt5", "l_toe", "L.Midfoot.Lat", "L.Toe.Tip", "L.Toe", "LMT5", "LTOE", "L.TO", "L_FM5"}},
  }};
  return rows;
}

}  // namespace

const char* landmark_name(Landmark l) {
  static const char* names[kLandmarkCount] = {"trunk_top", "hip",  "knee",    "shank_top",
                                              "ankle",     "heel", "forefoot"};
  return names[static_cast<int>(l)];
}

const std::vector<std::string>& marker_names(Landmark l, Side side) {
  const Row& row = table()[static_cast<int>(l)];
  return side == Side::kRight ? row.right : row.left;
}

bool landmark_optional(Landmark l, Side side) {
  return l == Landmark::kShankTop || (l == Landmark::kTrunkTop && side == Side::kLeft);
}

}  // namespace og::api
