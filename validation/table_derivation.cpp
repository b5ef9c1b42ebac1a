#include "table_derivation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "analysis/sampled_series.hpp"
#include "analysis/types.hpp"
#include "force_plate_sets.hpp"
#include "recordings.hpp"
#include "support_validation.hpp"

namespace og::api {
namespace {

// Per-phase RMS of residual series ([joint][sample], NaN-free where counted) of one leg.
PhaseRms phase_rms(const std::array<std::vector<double>, kLegJoints>& residual,
                   const std::vector<double>& time_s, const GaitEvents& events, Side side) {
  PhaseRms out{};
  for (int phase = 0; phase < 3; ++phase)
    for (int j = 0; j < kLegJoints; ++j) {
      double sum = 0;
      int count = 0;
      for (std::size_t i = 0; i < time_s.size(); ++i)
        if (static_cast<int>(leg_phase(events, side, time_s[i])) == phase &&
            std::isfinite(residual[j][i])) {
          sum += residual[j][i] * residual[j][i];
          ++count;
        }
      out[phase][j] = count ? std::sqrt(sum / count) : 0.0;
    }
  return out;
}

// Per phase and joint, the largest per-leg RMS on any recording with the lab's moments.
PhaseRms worst_leg_rms(Preset preset, const SupportPolicy& policy) {
  PhaseRms worst{};
  for (const LegResiduals& leg : leg_residuals(preset, policy)) {
    const PhaseRms r = phase_rms(leg.residual_nm_per_kg, leg.time_s, leg.events, leg.side);
    for (int phase = 0; phase < 3; ++phase)
      for (int j = 0; j < kLegJoints; ++j) worst[phase][j] = std::max(worst[phase][j], r[phase][j]);
  }
  return worst;
}

UncertaintyTable worst_leg_table(Preset preset) {
  UncertaintyTable table{};
  const int ko = static_cast<int>(MomentSource::kKinematicsOnly);
  const int bu = static_cast<int>(MomentSource::kBottomUp);
  const AnalysisOptions defaults;
  table[ko] = worst_leg_rms(preset, {defaults.double_support, defaults.cop_prior, false});
  table[bu] = worst_leg_rms(preset, {defaults.double_support, false, true});
  table[bu][static_cast<int>(LegPhase::kSwing)] = table[ko][static_cast<int>(LegPhase::kSwing)];
  return table;
}

ResidualPatterns residual_patterns(Preset preset) {
  const MomentResiduals r = moment_residuals(preset);
  ResidualPatterns p;
  p.time_s = r.time_s;
  p.events = r.events;
  for (int j = 0; j < kLegJoints; ++j) {
    p.residual_nm_per_kg[0][j] = r.kinematics_only[j];
    p.residual_nm_per_kg[1][j] = r.bottom_up[j];
    for (std::size_t i = 0; i < r.time_s.size(); ++i)
      if (!std::isfinite(p.residual_nm_per_kg[1][j][i]))
        p.residual_nm_per_kg[1][j][i] = r.kinematics_only[j][i];
  }
  for (int source = 0; source < 2; ++source)
    p.own_rms_nm_per_kg[source] =
        phase_rms(p.residual_nm_per_kg[source], p.time_s, p.events, Side::kRight);
  p.table = worst_leg_table(preset);
  const AnalysisOptions defaults;
  p.without_cop_prior = worst_leg_rms(preset, {defaults.double_support, false, false});
  return p;
}

std::array<double, kLegJoints> lab_moment_rate_limit() {
  std::array<double, kLegJoints> r{};
  for (const auto& set : force_plate_sets())
    for (int f = 0; f < 2; ++f)
      for (int j = 0; j < kLegJoints; ++j)
        r[j] = std::max(r[j],
                        max_rate_per_s(set.angles.time_s, set.moment_nm[f][j]) / set.body.mass_kg);
  return r;
}

}  // namespace

ValidatedTables derive_validated_tables() {
  ValidatedTables t;
  for (Preset preset : {Preset::kPaper6, Preset::kFoot7})
    t.patterns[static_cast<int>(preset)] = residual_patterns(preset);
  t.lab_moment_rate_limit_nm_per_kg_s = lab_moment_rate_limit();
  return t;
}

}  // namespace og::api
