#include "anthropometry.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "embedded_data.hpp"

namespace og {
namespace {

struct TableRow {
  double mass_fraction, com_from_proximal, rg_com, length_fraction;
};

TableRow row(const CsvTable& t, const std::string& name) {
  const auto seg = t.column_index("segment");
  for (const auto& cells : t.cells) {
    if (cells[seg] != name) continue;
    return {std::stod(cells[t.column_index("mass_fraction")]),
            std::stod(cells[t.column_index("com_from_proximal_fraction")]),
            std::stod(cells[t.column_index("rg_com_fraction")]),
            std::stod(cells[t.column_index("length_fraction_of_height")])};
  }
  throw std::runtime_error("anthropometry table has no segment '" + name + "'");
}

Vec2 foot_point(const CsvTable& t, const std::string& name, double scale) {
  const auto p = t.column_index("point");
  for (const auto& cells : t.cells)
    if (cells[p] == name)
      return scale * Vec2(std::stod(cells[t.column_index("x_fraction_of_height")]),
                          std::stod(cells[t.column_index("y_fraction_of_height")]));
  throw std::runtime_error("foot geometry has no point '" + name + "'");
}

// A long bone whose frame runs distal -> proximal: the COM fraction is given from the proximal end.
Segment long_bone(const TableRow& r, double length, double body_mass) {
  Segment s;
  s.mass_kg = r.mass_fraction * body_mass;
  s.length_m = length;
  s.com_m = {0.0, (1.0 - r.com_from_proximal) * length};
  s.inertia_kgm2 = s.mass_kg * (r.rg_com * length) * (r.rg_com * length);
  return s;
}

}  // namespace

Body scale_body(double height_m, double mass_kg, const SegmentLengthOverrides& lengths,
                const MeasuredGeometry& measured) {
  static const CsvTable table = parse_csv(embedded::anthropometry_csv());
  static const CsvTable foot_table = parse_csv(embedded::foot_geometry_csv());
  Body b;
  b.height_m = height_m;
  b.mass_kg = mass_kg;

  const TableRow shank = row(table, "shank"), thigh = row(table, "thigh"), hat = row(table, "hat"),
                 foot = row(table, "foot");
  b.shank = long_bone(shank, lengths.shank_m.value_or(shank.length_fraction * height_m), mass_kg);
  b.thigh = long_bone(thigh, lengths.thigh_m.value_or(thigh.length_fraction * height_m), mass_kg);

  // HAT: proximal end is the hip (GTR), COM 0.626 of GTR -> glenohumeral along hip -> rib cage.
  const double hat_len = lengths.hat_m.value_or(hat.length_fraction * height_m);
  b.hat.mass_kg = hat.mass_fraction * mass_kg;
  b.hat.length_m = hat_len;
  b.hat.com_m = measured.hat_com_m.value_or(Vec2(0.0, hat.com_from_proximal * hat_len));
  b.hat.inertia_kgm2 = b.hat.mass_kg * (hat.rg_com * hat_len) * (hat.rg_com * hat_len);

  // Foot: geometry measured on Winter's subject, scaled by height (or by the given foot length).
  const double nominal_len = foot.length_fraction * height_m;
  const double foot_len = lengths.foot_m.value_or(nominal_len);
  const double scale = height_m * foot_len / nominal_len;
  b.foot.heel_m = measured.foot_heel_m.value_or(foot_point(foot_table, "heel", scale));
  b.foot.toe_m = measured.foot_toe_m.value_or(foot_point(foot_table, "toe", scale));
  b.foot.body.com_m = measured.foot_com_m.value_or(foot_point(foot_table, "com", scale));
  b.foot.body.mass_kg = foot.mass_fraction * mass_kg;
  b.foot.body.length_m = foot_len;
  b.foot.body.inertia_kgm2 =
      b.foot.body.mass_kg * (foot.rg_com * foot_len) * (foot.rg_com * foot_len);
  return b;
}

namespace {

struct JensenRow {
  double age_years;
  std::string source;
  MassFractions f;
};

std::vector<JensenRow> jensen_rows() {
  const CsvTable t = parse_csv(embedded::jensen_child_csv());
  std::vector<JensenRow> rows;
  const auto pct = [&](const std::vector<std::string>& c, const char* name) {
    return std::stod(c[t.column_index(name)]) / 100.0;
  };
  for (const auto& c : t.cells) {
    JensenRow r{std::stod(c[t.column_index("age_years")]), c[t.column_index("source")], {}};
    r.f.thigh = pct(c, "thigh"), r.f.shank = pct(c, "leg"), r.f.foot = pct(c, "foot");
    r.f.hat = 1.0 - 2.0 * (r.f.thigh + r.f.shank + r.f.foot);
    rows.push_back(r);
  }
  return rows;
}

std::string age_words(double a) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", a);
  return b;
}

}  // namespace

std::optional<MassFractions> paediatric_mass_fractions(double age_years) {
  static const std::vector<JensenRow> rows = jensen_rows();
  if (rows.empty() || age_years >= rows.back().age_years) return std::nullopt;
  if (age_years <= rows.front().age_years) {
    MassFractions f = rows.front().f;
    f.source = rows.front().source + "'s boys at " + age_words(rows.front().age_years) +
               " years (the youngest age tabulated)";
    return f;
  }
  std::size_t i = 1;
  while (rows[i].age_years < age_years) ++i;
  const JensenRow &a = rows[i - 1], &b = rows[i];
  const double w = (age_years - a.age_years) / (b.age_years - a.age_years);
  const auto mix = [w](double x, double y) { return x + w * (y - x); };
  MassFractions f{mix(a.f.foot, b.f.foot), mix(a.f.shank, b.f.shank), mix(a.f.thigh, b.f.thigh),
                  mix(a.f.hat, b.f.hat), ""};
  f.source = "Jensen's boys, linear in age between " + a.source + " at " + age_words(a.age_years) +
             " and " + b.source + " at " + age_words(b.age_years) + " years";
  return f;
}

Body with_mass_fractions(Body b, const MassFractions& f) {
  const auto set = [&](Segment& s, double fraction) {
    const double m = fraction * b.mass_kg;
    if (s.mass_kg > 0) s.inertia_kgm2 *= m / s.mass_kg;
    s.mass_kg = m;
  };
  set(b.foot.body, f.foot);
  set(b.shank, f.shank);
  set(b.thigh, f.thigh);
  set(b.hat, f.hat);
  return b;
}

}  // namespace og
