// write_validated_tables OUT.cpp: derives the validation's tables (analysis/validated_tables.hpp)
// and writes them as a C++ file defining og::api::validated_tables(), for the build to compile in.
// Every double is written with 17 significant digits, so the compiled-in tables equal the
// derivation exactly.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

#include "validation/table_derivation.hpp"

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "kNaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class Range>
std::string list(const Range& values) {
  std::string out = "{";
  for (double v : values) out += number(v) + ",";
  return out + "}";
}

// "[1][2]"
std::string brackets(std::initializer_list<int> indices) {
  std::string out;
  for (int i : indices) {
    out += '[';
    out += std::to_string(i);
    out += ']';
  }
  return out;
}

void write_patterns(std::ostream& out, const og::api::ResidualPatterns& p, int preset) {
  const std::string name = "  t.patterns" + brackets({preset});
  out << name << ".time_s = " << list(p.time_s) << ";\n";
  const auto& e = p.events;
  out << name << ".events = {" << number(e.heel_strike_r_s) << ", " << number(e.toe_off_l_s) << ", "
      << number(e.heel_strike_l_s) << ", " << number(e.toe_off_r_s) << ", "
      << number(e.stride_time_s) << "};\n";
  for (int source = 0; source < 2; ++source)
    for (int j = 0; j < og::api::kLegJoints; ++j) {
      out << name << ".residual_nm_per_kg" << brackets({source, j}) << " = "
          << list(p.residual_nm_per_kg[source][j]) << ";\n";
      for (int phase = 0; phase < 3; ++phase) {
        const std::string cell = brackets({source, phase, j});
        out << name << ".own_rms_nm_per_kg" << cell << " = "
            << number(p.own_rms_nm_per_kg[source][phase][j]) << ";\n";
        out << name << ".table" << cell << " = " << number(p.table[source][phase][j]) << ";\n";
        out << name << ".lab_worst_leg" << cell << " = "
            << number(p.lab_worst_leg[source][phase][j]) << ";\n";
        out << name << ".margin" << cell << " = " << number(p.margin[source][phase][j]) << ";\n";
      }
    }
  for (int phase = 0; phase < 3; ++phase)
    for (int j = 0; j < og::api::kLegJoints; ++j)
      for (const auto& [field, figures] : {std::pair{".without_cop_prior", &p.without_cop_prior},
                                           std::pair{".without_hip_path", &p.without_hip_path}})
        out << name << field << brackets({phase, j}) << " = " << number((*figures)[phase][j])
            << ";\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_validated_tables OUT.cpp\n";
    return 2;
  }
  const og::api::ValidatedTables tables = og::api::derive_validated_tables();
  std::ostringstream out;
  out << "// Generated at build time by tools/write_validated_tables.cpp. Do not edit.\n"
      << "#include <limits>\n\n#include \"analysis/validated_tables.hpp\"\n\n"
      << "namespace og::api {\nnamespace {\n\n"
      << "[[maybe_unused]] constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();\n\n"
      << "ValidatedTables built() {\n  ValidatedTables t;\n";
  for (int preset = 0; preset < 2; ++preset) write_patterns(out, tables.patterns[preset], preset);
  out << "  t.lab_moment_rate_limit_nm_per_kg_s = "
      << list(tables.lab_moment_rate_limit_nm_per_kg_s) << ";\n"
      << "  t.corpus_range = {" << list(tables.corpus_range.speed_m_s) << ", "
      << list(tables.corpus_range.height_m) << ", "
      << list(tables.corpus_range.stance_knee_flexion_deg) << "};\n"
      << "  return t;\n}\n\n}  // namespace\n\n"
      << "const ValidatedTables& validated_tables() {\n"
      << "  static const ValidatedTables tables = built();\n  return tables;\n}\n\n"
      << "}  // namespace og::api\n";
  std::ofstream file(argv[1]);
  file << out.str();
  return file.good() ? 0 : 1;
}
