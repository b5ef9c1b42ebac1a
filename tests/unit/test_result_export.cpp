// The files labs compare: inverse-dynamics .sto with OpenSim's names and signs, the ground
// reactions in the external-loads layout (read back by our own force-plate reader, they give the
// moments they came from), and the CSV with the subject, the options and K with its interval.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/default_gait.hpp"
#include "formats/csv_export.hpp"
#include "formats/grf_text.hpp"
#include "formats/sto_export.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::test::analysed;

using og::test::sample;

json mot_request() {
  const auto& e = og::api::default_gait().events;
  const double T = e.stride_time_s;
  return {{"subject", {{"height_m", 1.62}, {"mass_kg", 56.7}}},
          {"kinematics",
           {{"format", "mot"},
            {"text", sample("winter_gait.mot")},
            {"events",
             {{"heel_strike_r_s", T},
              {"toe_off_l_s", T + e.toe_off_l_s},
              {"heel_strike_l_s", T + e.heel_strike_l_s},
              {"toe_off_r_s", T + e.toe_off_r_s},
              {"stride_time_s", T}}}}},
          {"options", {{"fit", {{"method", "none"}}}}}};
}

// The .sto's rows after its labels, as numbers, and the labels.
struct Sto {
  std::vector<std::string> labels;
  std::vector<std::vector<double>> rows;
};
Sto read_sto(const std::string& text) {
  Sto out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line) && line != "endheader") {
  }
  std::getline(in, line);
  std::stringstream l(line);
  for (std::string name; l >> name;) out.labels.push_back(name);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> row;
    for (double v; r >> v;) row.push_back(v);
    if (!row.empty()) out.rows.push_back(row);
  }
  return out;
}

TEST(ResultExport, InverseDynamicsStoHasOpenSimNamesAndSigns) {
  const auto r = analysed(mot_request());
  const Sto sto = read_sto(og::api::inverse_dynamics_sto(r));
  ASSERT_EQ(sto.labels.size(), 7u);
  EXPECT_EQ(sto.labels[1], "hip_flexion_r_moment");
  EXPECT_EQ(sto.labels[2], "knee_angle_r_moment");
  EXPECT_EQ(sto.labels[3], "ankle_angle_r_moment");
  ASSERT_EQ(sto.rows.size(), r.time_s.size());
  const std::size_t i = 48;  // late right stance: plantarflexor moment, the ankle column negative
  EXPECT_NEAR(sto.rows[i][0], r.stride.start_s + r.time_s[i], 1e-7);
  EXPECT_NEAR(sto.rows[i][1], -r.moments_nm[2][i], 1e-6);  // hip: flexion +
  EXPECT_NEAR(sto.rows[i][2], r.moments_nm[1][i], 1e-6);   // gait2392 knee: extension +
  EXPECT_NEAR(sto.rows[i][3], -r.moments_nm[0][i], 1e-6);  // ankle: dorsiflexion +
  EXPECT_GT(r.moments_nm[0][i], 30);
}

// Over right single support, away from its ends, the right foot carries the whole body and its
// force is smooth, so the force-plate path's filter changes it little: the moments it gives back
// test where the export put the CoP (the least-effort split switches the feet's forces abruptly
// at the ends of double support, and the 6 Hz filter spreads that over about 0.1 s).
TEST(ResultExport, ExternalLoadsReadBackGiveTheMomentsTheyCameFrom) {
  const auto predicted = analysed(mot_request());
  const std::string loads = og::api::external_loads_sto(predicted);
  const auto plates = og::api::parse_grf_mot(loads);
  ASSERT_EQ(plates.plates.size(), 2u);
  EXPECT_EQ(plates.plates[0].name, "r_ground_force");
  EXPECT_EQ(plates.plates[1].name, "l_ground_force");
  json again = mot_request();
  again["grf"] = {{"format", "sto"}, {"text", loads}};
  const auto measured = analysed(again);
  for (const auto& c : measured.plates) EXPECT_EQ(c.decided_by, "nearest_foot");
  const auto& e = predicted.events;
  double sum = 0;
  int n = 0;
  for (int j = 0; j < 3; ++j)  // the right leg
    for (std::size_t i = 0; i < measured.time_s.size(); ++i) {
      const double t = measured.time_s[i];
      if (t < e.toe_off_l_s + 0.1 || t > e.heel_strike_l_s - 0.1) continue;
      sum += std::pow((measured.moments_nm[j][i] - predicted.moments_nm[j][i]) / 56.7, 2), ++n;
    }
  ASSERT_GT(n, 20);
  const double rms = std::sqrt(sum / n);
  std::printf("exported GRF read back: right-leg moments RMS %.4f N m/kg over single support\n",
              rms);
  EXPECT_LT(rms, 0.04);
}

TEST(ResultExport, CsvCarriesSubjectOptionsKAndSeries) {
  const auto r = analysed(mot_request());
  const std::string csv = og::api::result_csv(r);
  EXPECT_NE(csv.find("# subject: height_m 1.62, mass_kg 56.7"), std::string::npos);
  EXPECT_NE(csv.find("filter_cutoff_hz 6"), std::string::npos);
  EXPECT_NE(csv.find("OpenSim gait2392"), std::string::npos);
  char k[64];
  std::snprintf(k, sizeof k, "# k_nm_per_rad %.6g, interval", r.stiffness.k_opt_nm_per_rad);
  EXPECT_NE(csv.find(k), std::string::npos) << csv.substr(0, 800);
  std::stringstream in(csv);
  std::string line;
  int data = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (columns == 0) {
      columns = cells;
      EXPECT_EQ(line.rfind("percent_gait_cycle,time_s,moment_ankle_r_nm", 0), 0u);
      continue;
    }
    EXPECT_EQ(cells, columns);
    ++data;
  }
  EXPECT_EQ(data, static_cast<int>(r.time_s.size()));
}

}  // namespace
