#include "moment_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "validated_tables.hpp"

namespace og::api {
namespace {

// A pattern normalised to unit RMS in each phase, at a fraction of Winter's stride (periodic).
double unit_pattern(const ResidualPatterns& p, int source, int joint, double fraction) {
  const double stride = p.events.stride_time_s;
  const double t = stride * (fraction - std::floor(fraction));
  // The interval [time_s[i], time_s[i + 1]] holding t (the last one past the end).
  const auto inner = p.time_s.begin() + 1;
  const auto i = static_cast<std::size_t>(std::upper_bound(inner, p.time_s.end() - 1, t) - inner);
  const double u = (t - p.time_s[i]) / (p.time_s[i + 1] - p.time_s[i]);
  const auto& residual = p.residual_nm_per_kg[source][joint];
  const double r = (1 - u) * residual[i] + u * residual[i + 1];
  const double sigma =
      p.own_rms_nm_per_kg[source][static_cast<int>(leg_phase(p.events, Side::kRight, t))][joint];
  return sigma > 0 ? r / sigma : 0.0;
}

MomentSource source_at(const MomentProvenance& p, int side, std::size_t sample) {
  return p.bottom_up[side].size() > sample && p.bottom_up[side][sample]
             ? MomentSource::kBottomUp
             : MomentSource::kKinematicsOnly;
}

}  // namespace

const UncertaintyTable& validated_uncertainty(Preset preset) {
  return validated_tables().patterns[static_cast<int>(preset)].table;
}

LegPhase leg_phase(const GaitEvents& e, Side side, double t) {
  const bool double_support = t < e.toe_off_l_s || (t >= e.heel_strike_l_s && t < e.toe_off_r_s);
  if (double_support) return LegPhase::kDoubleSupport;
  const bool right_alone = t >= e.toe_off_l_s && t < e.heel_strike_l_s;
  return right_alone == (side == Side::kRight) ? LegPhase::kSingleSupport : LegPhase::kSwing;
}

std::vector<std::array<double, kJointCount>> moment_uncertainty_nm_per_kg(
    const MomentProvenance& p) {
  const ResidualPatterns& w = validated_tables().patterns[static_cast<int>(p.preset)];
  std::vector<std::array<double, kJointCount>> out(p.time_s.size());
  for (std::size_t i = 0; i < p.time_s.size(); ++i)
    for (Side side : {Side::kRight, Side::kLeft}) {
      const int s = static_cast<int>(side);
      const LegPhase leg = leg_phase(p.events, side, p.time_s[i]);
      const int phase = static_cast<int>(leg);
      const MomentSource source = source_at(p, s, i);
      const bool ko = source == MomentSource::kKinematicsOnly;
      const bool unvalidated = ko && p.roll_over_unvalidated[s] && leg != LegPhase::kSwing;
      for (int j = 0; j < kLegJoints; ++j) {
        double figure = w.table[static_cast<int>(source)][phase][j];
        if (unvalidated) figure = std::max(figure, w.without_cop_prior[phase][j]);
        if (ko && p.no_hip_path) figure = std::max(figure, w.without_hip_path[phase][j]);
        if (ko && p.outside_corpus) figure += w.margin[0][phase][j];
        if (ko && j == 0 && p.cop_off_foot_ankle_error_nm_per_kg[s].size() > i)
          figure += p.cop_off_foot_ankle_error_nm_per_kg[s][i];
        out[i][3 * s + j] = figure;
      }
    }
  return out;
}

std::vector<std::vector<std::array<double, kJointCount>>> moment_error_patterns_nm(
    const MomentProvenance& p, double body_mass_kg) {
  const ResidualPatterns& w = validated_tables().patterns[static_cast<int>(p.preset)];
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
