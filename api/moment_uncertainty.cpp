#include "moment_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "support_validation.hpp"
#include "types.hpp"
#include "validation.hpp"

namespace og::api {
namespace {

constexpr int kLegJoints = 3;  // ankle, knee, hip of one leg

// Per-phase RMS of residual series ([joint][sample], NaN-free where counted) of one leg.
using PhaseRms = std::array<std::array<double, kLegJoints>, 3>;  // [phase][joint]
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

// Winter's residual patterns for one preset, per source (the bottom-up one off the plate, in
// swing, is the kinematics-only one: no force is measured there), each with its own per-phase RMS;
// and the table: per source, phase and joint, the largest per-leg RMS on any recording with the
// lab's moments (api/support_validation), the swing's bottom-up figure being the kinematics-only.
struct ResidualPatterns {
  std::vector<double> time_s;
  GaitEvents events;
  std::array<std::array<std::vector<double>, kLegJoints>, 2> residual;  // [source][joint]
  std::array<PhaseRms, 2> own_rms{};                                    // [source]
  UncertaintyTable table{};
};

UncertaintyTable worst_leg_table(Preset preset) {
  UncertaintyTable table{};
  const int ko = static_cast<int>(MomentSource::kKinematicsOnly);
  const int bu = static_cast<int>(MomentSource::kBottomUp);
  const AnalysisOptions defaults;
  const SupportPolicy kinematics_only{defaults.double_support, defaults.cop_prior, false};
  const SupportPolicy bottom_up{defaults.double_support, false, true};
  for (const auto& [source, policy] : {std::pair{ko, kinematics_only}, std::pair{bu, bottom_up}})
    for (const LegResiduals& leg : leg_residuals(preset, policy)) {
      const PhaseRms r = phase_rms(leg.residual_nm_per_kg, leg.time_s, leg.events, leg.side);
      for (int phase = 0; phase < 3; ++phase)
        for (int j = 0; j < kLegJoints; ++j)
          table[source][phase][j] = std::max(table[source][phase][j], r[phase][j]);
    }
  table[bu][static_cast<int>(LegPhase::kSwing)] = table[ko][static_cast<int>(LegPhase::kSwing)];
  return table;
}

ResidualPatterns derive(Preset preset) {
  const MomentResiduals r = moment_residuals(preset);
  ResidualPatterns p;
  p.time_s = r.time_s;
  p.events = r.events;
  for (int j = 0; j < kLegJoints; ++j) {
    p.residual[0][j] = r.kinematics_only[j];
    p.residual[1][j] = r.bottom_up[j];
    for (std::size_t i = 0; i < r.time_s.size(); ++i)
      if (!std::isfinite(p.residual[1][j][i])) p.residual[1][j][i] = r.kinematics_only[j][i];
  }
  for (int source = 0; source < 2; ++source)
    p.own_rms[source] = phase_rms(p.residual[source], p.time_s, p.events, Side::kRight);
  p.table = worst_leg_table(preset);
  return p;
}

const ResidualPatterns& patterns(Preset preset) {
  if (preset == Preset::kPaper6) {
    static const ResidualPatterns paper6 = derive(Preset::kPaper6);
    return paper6;
  }
  static const ResidualPatterns foot7 = derive(Preset::kFoot7);
  return foot7;
}

// A pattern normalised to unit RMS in each phase, at a fraction of Winter's stride (periodic).
double unit_pattern(const ResidualPatterns& p, int source, int joint, double fraction) {
  const double stride = p.events.stride_time_s;
  const double t = stride * (fraction - std::floor(fraction));
  std::size_t i = 0;
  while (i + 2 < p.time_s.size() && p.time_s[i + 1] <= t) ++i;
  const double u = (t - p.time_s[i]) / (p.time_s[i + 1] - p.time_s[i]);
  const double r = (1 - u) * p.residual[source][joint][i] + u * p.residual[source][joint][i + 1];
  const double sigma =
      p.own_rms[source][static_cast<int>(leg_phase(p.events, Side::kRight, t))][joint];
  return sigma > 0 ? r / sigma : 0.0;
}

MomentSource source_at(const MomentProvenance& p, int side, std::size_t sample) {
  return p.bottom_up[side].size() > sample && p.bottom_up[side][sample]
             ? MomentSource::kBottomUp
             : MomentSource::kKinematicsOnly;
}

}  // namespace

const UncertaintyTable& validated_uncertainty(Preset preset) { return patterns(preset).table; }

LegPhase leg_phase(const GaitEvents& e, Side side, double t) {
  const bool double_support = t < e.toe_off_l_s || (t >= e.heel_strike_l_s && t < e.toe_off_r_s);
  if (double_support) return LegPhase::kDoubleSupport;
  const bool right_alone = t >= e.toe_off_l_s && t < e.heel_strike_l_s;
  return right_alone == (side == Side::kRight) ? LegPhase::kSingleSupport : LegPhase::kSwing;
}

std::vector<std::array<double, kJointCount>> moment_uncertainty_nm_per_kg(
    const MomentProvenance& p) {
  const UncertaintyTable& table = validated_uncertainty(p.preset);
  std::vector<std::array<double, kJointCount>> out(p.time_s.size());
  for (std::size_t i = 0; i < p.time_s.size(); ++i)
    for (Side side : {Side::kRight, Side::kLeft}) {
      const int s = static_cast<int>(side);
      const int phase = static_cast<int>(leg_phase(p.events, side, p.time_s[i]));
      const int source = static_cast<int>(source_at(p, s, i));
      for (int j = 0; j < kLegJoints; ++j) out[i][3 * s + j] = table[source][phase][j];
    }
  return out;
}

std::vector<std::vector<std::array<double, kJointCount>>> moment_error_patterns_nm(
    const MomentProvenance& p, double body_mass_kg) {
  const ResidualPatterns& w = patterns(p.preset);
  const auto sigma = moment_uncertainty_nm_per_kg(p);
  const double stride = p.events.stride_time_s;
  std::vector<std::vector<std::array<double, kJointCount>>> out;
  for (int shift_pct = 0; shift_pct < 100; shift_pct += 5)
    for (double sign : {1.0, -1.0}) {
      std::vector<std::array<double, kJointCount>> series(p.time_s.size());
      for (std::size_t i = 0; i < p.time_s.size(); ++i)
        for (Side side : {Side::kRight, Side::kLeft}) {
          const int s = static_cast<int>(side);
          const double heel_strike = side == Side::kRight ? 0.0 : p.events.heel_strike_l_s;
          const double fraction = (p.time_s[i] - heel_strike) / stride + shift_pct / 100.0;
          const int source = static_cast<int>(source_at(p, s, i));
          for (int j = 0; j < kLegJoints; ++j)
            series[i][3 * s + j] =
                sign * body_mass_kg * sigma[i][3 * s + j] * unit_pattern(w, source, j, fraction);
        }
      out.push_back(std::move(series));
    }
  return out;
}

}  // namespace og::api
