#pragma once
// What the analysis takes from the validation recordings (validation/force_plate_sets, run through
// validation/recordings and validation/support_validation): per model preset, Winter's
// moment-residual patterns and the worst-leg uncertainty table; and the fastest moment change the
// labs' own inverse dynamics show. They depend on the model and the recordings only, not on a
// request, so the build derives them once: write_validated_tables (tools/) calls
// derive_validated_tables() (validation/table_derivation.hpp) and writes the result as C++, which
// the libraries compile in. A process then reads them instead of running the validation (several ms
// per CLI call). A unit test holds the compiled-in tables equal to a fresh derivation.
#include <array>
#include <vector>

#include "core/gait_cycle.hpp"
#include "corpus_coverage.hpp"
#include "moment_uncertainty.hpp"

namespace og::api {

constexpr int kLegJoints = 3;  // ankle, knee, hip of one leg

// Per-phase RMS of one leg's residuals: [phase (LegPhase)][joint].
using PhaseRms = std::array<std::array<double, kLegJoints>, 3>;

// Winter's residual patterns for one preset, per source (MomentSource; the bottom-up one off the
// plate, in swing, is the kinematics-only one: no force is measured there), each with its own
// per-phase RMS; and the table: per source, phase and joint, the largest per-leg RMS on any
// recording with the lab's moments, the swing's bottom-up figure being the kinematics-only one.
struct ResidualPatterns {
  std::vector<double> time_s;
  // What the response states (table, without_cop_prior, without_hip_path) is calibrated on the
  // validation corpus by leaving one lab out (validation/table_derivation.cpp): per cell, the
  // corpus's worst leg plus margin, the largest amount by which a lab's worst leg exceeded the
  // worst leg of the other labs (at least 0). lab_worst_leg is the worst leg of Winter's subject
  // and the child alone (`orthogait validate`'s support rows).
  GaitEvents events;
  std::array<std::array<std::vector<double>, kLegJoints>, 2> residual_nm_per_kg;  // [source][joint]
  std::array<PhaseRms, 2> own_rms_nm_per_kg{};                                    // [source]
  UncertaintyTable table{};
  // Kinematics only with the CoP prior off, the worst leg: what applies where the prior's
  // roll-over was not validated (a foot that never lands flat).
  PhaseRms without_cop_prior{};
  // Kinematics only without hip-centre paths (a request that gives none), the worst leg.
  PhaseRms without_hip_path{};
  UncertaintyTable lab_worst_leg{};
  UncertaintyTable margin{};
};

struct ValidatedTables {
  std::array<ResidualPatterns, 2> patterns;  // [Preset]
  // Per joint (ankle, knee, hip): the largest |dM/dt| / mass of any lab's moments.
  std::array<double, kLegJoints> lab_moment_rate_limit_nm_per_kg_s{};
  // The corpus's speeds, statures and stance knee flexion, over the strides with the lab's
  // moments: outside them a request's kinematics-only figures get the margin once more.
  CorpusRange corpus_range;
};

// The build's tables (generated/validated_tables.cpp); write_validated_tables itself links a
// definition that derives them at first use (validated_tables_derived.cpp).
const ValidatedTables& validated_tables();

}  // namespace og::api
