#include "measurements_json.hpp"

#include "request_fields.hpp"

namespace og::api {
namespace {

constexpr const char* kPath = "subject.measurements_m";

struct Bounds {
  double lo, hi;
};
// Plausible for a child of 1 m to a tall adult.
constexpr Bounds kLegLengthM{0.3, 1.4}, kJointWidthM{0.03, 0.25}, kInterAsisM{0.1, 0.5},
    kAsisTrochanterM{0.02, 0.2}, kMarkerDiameterM{0.003, 0.04};

// One number for both legs, or {"right", "left"} (either may be left out).
void sided(const nlohmann::json& j, const char* key, Bounds b,
           std::array<std::optional<double>, 2>& out) {
  if (!j.contains(key)) return;
  const std::string field = join(kPath, key);
  if (!j[key].is_object()) {
    out[0] = out[1] = number(j[key], field, b.lo, b.hi);
    return;
  }
  only_keys(j[key], field, {"right", "left"});
  if (j[key].contains("right")) out[0] = number(j[key]["right"], join(field, "right"), b.lo, b.hi);
  if (j[key].contains("left")) out[1] = number(j[key]["left"], join(field, "left"), b.lo, b.hi);
}

void single(const nlohmann::json& j, const char* key, Bounds b, std::optional<double>& out) {
  if (j.contains(key)) out = number(j[key], join(kPath, key), b.lo, b.hi);
}

}  // namespace

SubjectMeasurements parse_measurements(const nlohmann::json& subject) {
  SubjectMeasurements m;
  if (!subject.is_object() || !subject.contains("measurements_m")) return m;
  const nlohmann::json& j = object_at(subject["measurements_m"], kPath);
  only_keys(j, kPath,
            {"leg_length", "knee_width", "ankle_width", "asis_trochanter", "inter_asis",
             "marker_diameter"});
  sided(j, "leg_length", kLegLengthM, m.leg_length);
  sided(j, "knee_width", kJointWidthM, m.knee_width);
  sided(j, "ankle_width", kJointWidthM, m.ankle_width);
  sided(j, "asis_trochanter", kAsisTrochanterM, m.asis_trochanter);
  single(j, "inter_asis", kInterAsisM, m.inter_asis);
  single(j, "marker_diameter", kMarkerDiameterM, m.marker_diameter);
  return m;
}

}  // namespace og::api
