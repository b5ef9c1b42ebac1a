#pragma once
// How far the analysis's moments can be trusted, per joint and per phase of each leg, from the
// validation corpus (validation/force_plate_sets: three labs, a child with cerebral palsy among
// them): the RMS error of kinematics-only moments under the default policy, and of bottom-up
// moments where a leg's force plate was given; per cell the corpus's worst leg plus the margin by
// which a lab left out exceeded the others' worst leg (docs/corpus.md). Derived from
// validation/support_validation when the project is built (analysis/validated_tables.hpp), so it
// always matches the model; a unit test holds the table against `orthogait validate`.
#include <array>
#include <vector>

#include "core/chain.hpp"
#include "core/gait_cycle.hpp"
#include "core/joints.hpp"

namespace og::api {

enum class LegPhase { kSingleSupport, kDoubleSupport, kSwing };
enum class MomentSource { kKinematicsOnly, kBottomUp };

// RMS error (N m/kg) by [source][phase][ankle, knee, hip].
using UncertaintyTable = std::array<std::array<std::array<double, 3>, 3>, 2>;
const UncertaintyTable& validated_uncertainty(Preset preset);

LegPhase leg_phase(const GaitEvents& events, Side side, double t_s);

// The moments' samples as the uncertainty needs them: times, events, which legs were solved
// bottom-up at each sample ([right, left]), and which legs' stance the CoP prior's roll-over was
// not validated for (a foot that never lands flat): there a kinematics-only moment gets the
// larger of its figure and the one without the prior. Without a hip path a kinematics-only moment
// gets the larger of its figure and the corpus's without one; outside the corpus's speeds,
// statures or stance knee flexion (corpus_coverage.hpp) it gets the held-out margin once more.
// Where a kinematics-only foot's CoP lies off the foot, its ankle figure gets the least error that
// implies added (cop_off_foot_ankle_error_nm_per_kg, per foot and sample; empty: none).
struct MomentProvenance {
  Preset preset;
  GaitEvents events;
  std::vector<double> time_s;
  std::array<std::vector<bool>, 2> bottom_up;
  std::array<bool, 2> roll_over_unvalidated{};
  bool no_hip_path = false;
  bool outside_corpus = false;
  std::array<std::vector<double>, 2> cop_off_foot_ankle_error_nm_per_kg{};
};

// Per sample, per joint (kJointNames order): the RMS error that applies there (N m/kg).
std::vector<std::array<double, kJointCount>> moment_uncertainty_nm_per_kg(
    const MomentProvenance& p);

// Plausible moment errors for this request (N m): Winter's measured residual patterns, each
// normalised to unit RMS per phase, shifted around the cycle in 5 % steps, with both signs, and
// scaled to the request's per-sample uncertainty and body mass. 40 series.
std::vector<std::vector<std::array<double, kJointCount>>> moment_error_patterns_nm(
    const MomentProvenance& p, double body_mass_kg);

}  // namespace og::api
