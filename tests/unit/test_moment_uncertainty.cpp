// The moments' uncertainty per request: the validated figure of each leg's source and phase, and
// error patterns that reproduce Winter's measured residuals where the request is his gait.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "analysis/default_gait.hpp"
#include "analysis/moment_uncertainty.hpp"
#include "validation/recordings.hpp"
#include "validation/table_derivation.hpp"

namespace {

using namespace og;
using namespace og::api;

MomentProvenance winter_provenance(bool right_bottom_up) {
  const DefaultGait& g = default_gait();
  MomentProvenance p{Preset::kFoot7, g.events, g.angles.time_s, {}};
  p.bottom_up[0].assign(p.time_s.size(), right_bottom_up);
  p.bottom_up[1].assign(p.time_s.size(), false);
  return p;
}

TEST(MomentUncertainty, EachLegGetsTheFigureOfItsSourceAndPhase) {
  const auto& table = validated_uncertainty(Preset::kFoot7);
  for (bool bottom_up : {false, true}) {
    const MomentProvenance p = winter_provenance(bottom_up);
    const auto u = moment_uncertainty_nm_per_kg(p);
    for (std::size_t i = 0; i < p.time_s.size(); ++i)
      for (Side side : {Side::kRight, Side::kLeft}) {
        const int s = static_cast<int>(side);
        const int source = side == Side::kRight && bottom_up ? 1 : 0;
        const int phase = static_cast<int>(leg_phase(p.events, side, p.time_s[i]));
        for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(u[i][3 * s + j], table[source][phase][j]);
      }
  }
  // Bottom-up single-support moments are surer than kinematics-only ones at every joint (stated:
  // 0.09 / 0.04 / 0.23 against 0.46 / 0.70 / 0.83 N m/kg, docs/corpus.md).
  const int ss = static_cast<int>(LegPhase::kSingleSupport);
  for (int j = 0; j < 3; ++j) EXPECT_LT(1.5 * table[1][ss][j], table[0][ss][j]);
}

// Where a kinematics-only foot's CoP lies off the foot, its ankle figure gets that CoP's least
// error added; the knee and hip keep theirs, and a leg solved from its plate is not widened.
TEST(MomentUncertainty, ACopOffTheFootWidensThatSamplesKinematicsOnlyAnkle) {
  MomentProvenance p = winter_provenance(true);
  const auto before = moment_uncertainty_nm_per_kg(p);
  for (auto& leg : p.cop_off_foot_ankle_error_nm_per_kg) leg.assign(p.time_s.size(), 0.0);
  p.cop_off_foot_ankle_error_nm_per_kg[0][5] = 0.7;  // the right leg, on its plate
  p.cop_off_foot_ankle_error_nm_per_kg[1][5] = 0.9;
  const auto after = moment_uncertainty_nm_per_kg(p);
  for (std::size_t i = 0; i < p.time_s.size(); ++i)
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_DOUBLE_EQ(after[i][j], before[i][j] + (i == 5 && j == 3 ? 0.9 : 0.0)) << i << " " << j;
}

// Winter's residual, phase by phase scaled from its own RMS to the table's (the worst leg's).
TEST(MomentUncertainty, TheUnshiftedPatternIsWintersResidualAtTheTablesSize) {
  const DefaultGait& g = default_gait();
  const MomentProvenance p = winter_provenance(false);
  const auto patterns = moment_error_patterns_nm(p, g.mass_kg);
  ASSERT_EQ(patterns.size(), 40u);
  const MomentResiduals r = moment_residuals(Preset::kFoot7);
  const auto& table = validated_uncertainty(Preset::kFoot7);
  std::array<std::array<double, 3>, 3> sum{}, count{};
  for (std::size_t i = 0; i < p.time_s.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const int phase = static_cast<int>(leg_phase(p.events, Side::kRight, p.time_s[i]));
      sum[phase][j] += r.kinematics_only[j][i] * r.kinematics_only[j][i];
      count[phase][j] += 1;
    }
  for (std::size_t i = 0; i + 1 < p.time_s.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const int phase = static_cast<int>(leg_phase(p.events, Side::kRight, p.time_s[i]));
      const double own = std::sqrt(sum[phase][j] / count[phase][j]);
      EXPECT_NEAR(patterns[0][i][j], r.kinematics_only[j][i] * table[0][phase][j] / own * g.mass_kg,
                  1e-6)
          << i << " " << j;
    }
  for (std::size_t i = 0; i < p.time_s.size(); ++i)  // the second series: the opposite sign
    EXPECT_DOUBLE_EQ(patterns[1][i][0], -patterns[0][i][0]);
}

}  // namespace

// The build writes the validation's tables once (tools/write_validated_tables.cpp); what a process
// reads must be exactly what the validation gives now, value for value.
TEST(ValidatedTables, TheCompiledInTablesEqualAFreshDerivation) {
  const ValidatedTables& built = validated_tables();
  const ValidatedTables derived = derive_validated_tables();
  for (int preset = 0; preset < 2; ++preset) {
    const ResidualPatterns& b = built.patterns[preset];
    const ResidualPatterns& d = derived.patterns[preset];
    ASSERT_FALSE(d.time_s.empty());
    EXPECT_EQ(b.time_s, d.time_s);
    EXPECT_EQ(b.events.heel_strike_r_s, d.events.heel_strike_r_s);
    EXPECT_EQ(b.events.toe_off_l_s, d.events.toe_off_l_s);
    EXPECT_EQ(b.events.heel_strike_l_s, d.events.heel_strike_l_s);
    EXPECT_EQ(b.events.toe_off_r_s, d.events.toe_off_r_s);
    EXPECT_EQ(b.events.stride_time_s, d.events.stride_time_s);
    for (int source = 0; source < 2; ++source)
      for (int j = 0; j < 3; ++j) {
        const auto& bs = b.residual_nm_per_kg[source][j];
        const auto& ds = d.residual_nm_per_kg[source][j];
        ASSERT_EQ(bs.size(), ds.size());
        for (std::size_t i = 0; i < ds.size(); ++i)
          if (std::isnan(ds[i]))
            EXPECT_TRUE(std::isnan(bs[i]));
          else
            EXPECT_EQ(bs[i], ds[i]);
        for (int phase = 0; phase < 3; ++phase) {
          EXPECT_EQ(b.own_rms_nm_per_kg[source][phase][j], d.own_rms_nm_per_kg[source][phase][j]);
          EXPECT_EQ(b.table[source][phase][j], d.table[source][phase][j]);
          EXPECT_EQ(b.lab_worst_leg[source][phase][j], d.lab_worst_leg[source][phase][j]);
          EXPECT_EQ(b.margin[source][phase][j], d.margin[source][phase][j]);
          EXPECT_EQ(b.without_hip_path[phase][j], d.without_hip_path[phase][j]);
          EXPECT_EQ(b.without_cop_prior[phase][j], d.without_cop_prior[phase][j]);
        }
      }
  }
  EXPECT_EQ(built.lab_moment_rate_limit_nm_per_kg_s, derived.lab_moment_rate_limit_nm_per_kg_s);
  for (double r : derived.lab_moment_rate_limit_nm_per_kg_s) EXPECT_GT(r, 1.0);
}
