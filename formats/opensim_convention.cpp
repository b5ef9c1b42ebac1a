#include "opensim_convention.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace og::api {
namespace {

// A walking knee flexes about 60 deg in swing and 15-20 deg in loading; hyperextension beyond
// 10 deg is rare. A peak of this size the "wrong" way is therefore a sign convention, not a gait.
constexpr double kClearFlexionDeg = 20;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string deg_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

struct HeaderHit {
  OpenSimConvention convention;
  std::string line;
};

// A header line that names the model, e.g. "model=Rajagopal2015.osim" or a free-text comment.
std::optional<HeaderHit> convention_in_header(const std::vector<std::string>& lines) {
  static const std::vector<std::pair<const char*, OpenSimConvention>> names = {
      {"rajagopal", OpenSimConvention::kRajagopal},  {"laiarnold", OpenSimConvention::kRajagopal},
      {"lai_arnold", OpenSimConvention::kRajagopal}, {"lai-arnold", OpenSimConvention::kRajagopal},
      {"laiuhlrich", OpenSimConvention::kRajagopal}, {"gait2392", OpenSimConvention::kGait2392},
      {"gait2354", OpenSimConvention::kGait2392},    {"gait10dof", OpenSimConvention::kGait2392},
      {"gait_2392", OpenSimConvention::kGait2392}};
  std::optional<HeaderHit> hit;
  for (const auto& line : lines) {
    const std::string l = lower(line);
    for (const auto& [name, convention] : names) {
      if (l.find(name) == std::string::npos) continue;
      if (hit && hit->convention != convention) return std::nullopt;  // names both: no evidence
      hit = HeaderHit{convention, line};
    }
  }
  return hit;
}

// Coordinates only the Rajagopal family has: the knee's second (beta) coordinate, the patella's
// coupler. Not the arms: gait2392-legged full-body models have them too (Hamner 2010's, and the
// lab models built on it), with the knee flexing negative.
std::optional<std::string> rajagopal_coordinate(const std::vector<std::string>& coordinates) {
  static const std::vector<std::string> own = {"knee_angle_r_beta", "knee_angle_l_beta"};
  for (const auto& c : coordinates)
    if (std::find(own.begin(), own.end(), c) != own.end()) return c;
  return std::nullopt;
}

// The largest flexion and the largest excursion the other way of a knee under a convention (deg).
struct KneeRange {
  double flexion, opposite;
};

KneeRange knee_range(const KneeColumn& k, OpenSimConvention c) {
  const double s = knee_flexion_sign(c);
  KneeRange r{-1e9, -1e9};
  for (double v : k.deg)
    r.flexion = std::max(r.flexion, s * v), r.opposite = std::max(r.opposite, -s * v);
  return r;
}

bool flexes_clearly(const KneeRange& r) {
  return r.flexion >= kClearFlexionDeg && r.flexion > r.opposite;
}

std::string where(const KneeColumn& k) {
  return k.label + " (column " + std::to_string(k.column) + ")";
}

// The knees' own range decides when nothing else does: both must flex clearly one way.
void decide_from_knees(const std::vector<KneeColumn>& knees, ConventionChoice& c) {
  for (OpenSimConvention candidate : {OpenSimConvention::kGait2392, OpenSimConvention::kRajagopal})
    if (!knees.empty() && std::all_of(knees.begin(), knees.end(), [&](const KneeColumn& k) {
          return flexes_clearly(knee_range(k, candidate));
        })) {
      c.convention = candidate;
      c.source = ConventionSource::kKneeSign;
      c.evidence = std::string("the knees flex ") +
                   (candidate == OpenSimConvention::kRajagopal ? "positive" : "negative") +
                   " (peak " + deg_text(knee_range(knees.front(), candidate).flexion) + " deg in " +
                   knees.front().label + ")";
      return;
    }
  c.convention = OpenSimConvention::kGait2392;
  c.source = ConventionSource::kDefault;
  c.evidence = "neither the header, the coordinates nor the knees' range tell the model";
  c.warnings.push_back({"convention_assumed",
                        "the file's model family could not be told from its header, coordinates "
                        "or knee range; gait2392's signs (knee flexion negative) were assumed: "
                        "set 'kinematics.convention' if the file is Rajagopal's",
                        "kinematics.convention"});
}

// Each knee must flex the way the decided convention says somewhere in the file.
void check_knees(const std::vector<KneeColumn>& knees, ConventionChoice& c,
                 const std::string& field) {
  const char* name = convention_name(c.convention);
  for (const auto& k : knees) {
    const KneeRange r = knee_range(k, c.convention);
    if (r.opposite >= kClearFlexionDeg && r.opposite > r.flexion)
      throw RequestError(
          "convention_mismatch", field,
          where(k) + " never flexes more than " + deg_text(std::max(0.0, r.flexion)) +
              " deg the way " + name + " counts flexion (" +
              (c.convention == OpenSimConvention::kRajagopal ? "positive" : "negative") +
              ") but reaches " + deg_text(r.opposite) +
              " deg the other way: a walking knee flexes about 60 deg in swing, so the file "
              "looks like the other model family's (decided by " +
              convention_source_name(c.source) + ": " + c.evidence +
              "); set 'kinematics.convention' to gait2392 or rajagopal",
          ErrorKind::kUnprocessable);
    if (r.flexion < kClearFlexionDeg && c.source != ConventionSource::kDefault)
      c.warnings.push_back({"knee_flexes_little",
                            where(k) + " flexes at most " + deg_text(std::max(0.0, r.flexion)) +
                                " deg (and " + deg_text(std::max(0.0, r.opposite)) +
                                " deg the other way) in " + name +
                                "'s signs; a walking knee flexes about 60 deg in swing: check "
                                "the convention",
                            field});
  }
}

}  // namespace

std::optional<OpenSimConvention> parse_convention(const std::string& name) {
  if (name == "gait2392") return OpenSimConvention::kGait2392;
  if (name == "rajagopal") return OpenSimConvention::kRajagopal;
  return std::nullopt;
}

const char* convention_name(OpenSimConvention c) {
  return c == OpenSimConvention::kRajagopal ? "rajagopal" : "gait2392";
}

const char* convention_source_name(ConventionSource s) {
  switch (s) {
    case ConventionSource::kGiven:
      return "given";
    case ConventionSource::kHeader:
      return "header";
    case ConventionSource::kCoordinateSet:
      return "coordinate_set";
    case ConventionSource::kKneeSign:
      return "knee_sign";
    case ConventionSource::kDefault:
      return "default";
  }
  return "default";
}

double knee_flexion_sign(OpenSimConvention c) {
  return c == OpenSimConvention::kRajagopal ? 1.0 : -1.0;
}

ConventionChoice decide_convention(std::optional<OpenSimConvention> given,
                                   const std::vector<std::string>& header_lines,
                                   const std::vector<std::string>& coordinates,
                                   const std::vector<KneeColumn>& knees, const std::string& field) {
  ConventionChoice c;
  if (given) {
    c.convention = *given;
    c.source = ConventionSource::kGiven;
    c.evidence = "kinematics.convention";
    check_knees(knees, c, "kinematics.convention");
    return c;
  }
  if (const auto hit = convention_in_header(header_lines)) {
    c.convention = hit->convention;
    c.source = ConventionSource::kHeader;
    c.evidence = "header line '" + hit->line + "'";
  } else if (const auto coordinate = rajagopal_coordinate(coordinates)) {
    c.convention = OpenSimConvention::kRajagopal;
    c.source = ConventionSource::kCoordinateSet;
    c.evidence = "coordinate " + *coordinate;
  } else {
    decide_from_knees(knees, c);
    return c;
  }
  check_knees(knees, c, field);
  return c;
}

}  // namespace og::api
