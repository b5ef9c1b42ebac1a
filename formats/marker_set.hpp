#pragma once
// The sagittal marker set a .trc file is read with: which marker names stand for each landmark
// the planar model needs, in Winter's (Appendix A), OpenSim gait2392's and Vicon Plug-in Gait's
// naming, in one table (marker_set.cpp). The landmarks and the segment lines they give:
//   trunk_top (rib cage / shoulder) and hip (greater trochanter): the trunk, hip -> trunk_top;
//   hip and knee (lateral epicondyle): the thigh, knee -> hip;
//   shank_top (head of fibula; absent: the knee) and ankle (lateral malleolus): the shank;
//   heel and forefoot (5th metatarsal or toe): the foot, heel -> forefoot.
#include <optional>
#include <string>
#include <vector>

#include "core/gait_cycle.hpp"

namespace og::api {

enum class Landmark { kTrunkTop, kHip, kKnee, kShankTop, kAnkle, kHeel, kForefoot };
inline constexpr int kLandmarkCount = 7;

const char* landmark_name(Landmark l);

// The names that stand for a landmark on one side, in the table's order of preference (Winter's
// unsided names count as the right side: his subject was filmed from the right).
const std::vector<std::string>& marker_names(Landmark l, Side side);

// Whether the landmark may be missing: shank_top (the knee stands in), and the left trunk_top
// (the trunk line runs from the right hip, as Winter's).
bool landmark_optional(Landmark l, Side side);

// A marker's name as the tables match it: a "Subject:" prefix dropped, spaces trimmed, upper
// case (labs export RHEE, RHee and rhee alike), and without the separators between side and
// name (R ASIS, R_ASIS, R.ASIS and RASIS alike). The table's own names give their keys too.
std::string marker_key(const std::string& label);

// The keys of one file's labels, in order: marker_key of each, and a subject prefix joined with
// '_' ("Jo_Bloggs_RHEE") dropped where at least three quarters of the labels (four or more) carry
// that same prefix of two or more characters (so Qualisys' R_ and L_ sides are never taken
// for one). Where Vicon Nexus wrote a model's outputs under a suffix of its own (RAnkleMoment_M,
// the femur's axis point RFE_MO), the suffix is dropped (RANKLEMOMENT, RFEO) where the file has
// no point of that bare name.
std::vector<std::string> marker_keys(const std::vector<std::string>& labels);

}  // namespace og::api
