#include "clinical_landmarks.hpp"

#include <cmath>

#include "joint_centres.hpp"

namespace og::api {
namespace {

constexpr double kDefaultMarkerDiameterM = 0.014;  // Plug-in Gait's default

struct Names {
  std::vector<std::string> right, left;
  const std::vector<std::string>& of(Side s) const { return s == Side::kRight ? right : left; }
};

// RASIS/RPSIS: the RRIS40, Qualisys and Human Body Model sets' names (marker_set.cpp); REAS/REPS:
// MAC's French épines antéro- and postéro-supérieures (BTKData's Res16bits.c3d).
const Names kAsis{{"RASI", "R.ASIS", "R_IAS", "R_ASIS", "RASIS", "REAS"},
                  {"LASI", "L.ASIS", "L_IAS", "L_ASIS", "LASIS", "LEAS"}};
const Names kPsis{{"RPSI", "R.PSIS", "R_IPS", "R_PSIS", "RPSIS", "REPS"},
                  {"LPSI", "L.PSIS", "L_IPS", "L_PSIS", "LPSIS", "LEPS"}};
// V.Sacral: OpenSim's gait2392 and Motion Analysis' Helen Hayes; S2: Rajagopal's walk.
const std::vector<std::string> kSacrum = {"SACR", "VSAC", "SACRUM", "V.Sacral", "S2"};
// R.Thigh/R.Shank: Motion Analysis' Helen Hayes wands; r bar 1/2: BTS' Davis protocol.
const Names kThighWand{{"RTHI", "R.Ant.Fem.", "R.Thigh", "r bar 1"},
                       {"LTHI", "L.Ant.Fem.", "L.Thigh", "l bar 1"}};
const Names kShankWand{{"RTIB", "RSHA", "R.Ant.Tib.", "R.Shank", "r bar 2"},
                       {"LTIB", "LSHA", "L.Ant.Tib.", "L.Shank", "l bar 2"}};
// The centres the lab's software writes: pyCGM2's, then Nexus Plug-in Gait's segment points
// (femur proximal = hip, femur origin = knee, tibia origin = ankle).
const Names kHipCentre{{"RHJC", "RFEP"}, {"LHJC", "LFEP"}};
const Names kKneeCentre{{"RKJC", "RFEO"}, {"LKJC", "LFEO"}};
const Names kAnkleCentre{{"RAJC", "RTIO"}, {"LAJC", "LTIO"}};

struct Found {
  const Path3* path = nullptr;
  std::string name;
};

Found first_of(const PointLookup& points, const std::vector<std::string>& names) {
  for (const auto& n : names)
    if (const Path3* p = points(n)) return {p, n};
  return {};
}

std::string side_suffix(Side s) { return s == Side::kRight ? "_r" : "_l"; }
Path3 nan_path(std::size_t n) { return Path3(n, Eigen::Vector3d::Constant(std::nan(""))); }

double mean_distance(const Path3& a, const Path3& b) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (const double d = (a[i] - b[i]).norm(); std::isfinite(d)) sum += d, ++n;
  return n ? sum / n : std::nan("");
}

// The pelvis' markers: both ASIS and both PSIS (their midpoint) or the sacrum.
struct Pelvis {
  Found rasi, lasi, rpsi, lpsi, sacrum;
  bool complete() const {
    return rasi.path && lasi.path && ((rpsi.path && lpsi.path) || sacrum.path);
  }
  Eigen::Vector3d rear(std::size_t i) const {
    return sacrum.path && !(rpsi.path && lpsi.path) ? (*sacrum.path)[i]
                                                    : ((*rpsi.path)[i] + (*lpsi.path)[i]) / 2;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out = {rasi.name, lasi.name};
    if (rpsi.path && lpsi.path)
      out.insert(out.end(), {rpsi.name, lpsi.name});
    else
      out.push_back(sacrum.name);
    return out;
  }
};

Pelvis find_pelvis(const PointLookup& points) {
  return {first_of(points, kAsis.right), first_of(points, kAsis.left),
          first_of(points, kPsis.right), first_of(points, kPsis.left), first_of(points, kSacrum)};
}

class Builder {
 public:
  Builder(const PointLookup& points, const SubjectMeasurements& m, std::size_t frames)
      : points_(points), m_(m), n_(frames), pelvis_(find_pelvis(points)) {}

  ClinicalLandmarks build();

 private:
  void hip(Side s);
  void knee_or_ankle(Side s, Landmark l);
  void from_table(Side s, Landmark l);
  void trunk();
  std::optional<double> marker_radius();
  Path3& path(Side s, Landmark l) { return out_.path[static_cast<int>(s)][static_cast<int>(l)]; }
  void origin(Side s, Landmark l, std::string source, std::string method,
              std::vector<std::string> from) {
    out_.origins.push_back({std::string(landmark_name(l)) + side_suffix(s), std::move(source),
                            std::move(method), std::move(from)});
  }

  const PointLookup& points_;
  const SubjectMeasurements& m_;
  std::size_t n_;
  Pelvis pelvis_;
  ClinicalLandmarks out_;
  bool radius_noted_ = false;
  std::array<std::array<bool, 2>, 2> centre_{};  // [side][hip, knee]: a joint centre, not a marker
};

std::optional<double> Builder::marker_radius() {
  if (m_.marker_diameter) return *m_.marker_diameter / 2;
  if (!radius_noted_)
    out_.notes.push_back(
        "marker diameter 14 mm (Plug-in Gait's default; neither the file's PROCESSING nor "
        "subject.measurements_m.marker_diameter gives one)");
  radius_noted_ = true;
  return kDefaultMarkerDiameterM / 2;
}

void Builder::hip(Side s) {
  if (const Found c = first_of(points_, kHipCentre.of(s)); c.path) {
    path(s, Landmark::kHip) = *c.path;
    origin(s, Landmark::kHip, "file", "the lab's hip centre", {c.name});
    centre_[static_cast<int>(s)][0] = true;
    return;
  }
  if (!pelvis_.complete()) return from_table(s, Landmark::kHip);
  const int k = static_cast<int>(s);
  const auto& rasi = *pelvis_.rasi.path;
  const auto& lasi = *pelvis_.lasi.path;
  const double width = m_.inter_asis.value_or(mean_distance(rasi, lasi));
  const auto leg = m_.leg_length;
  const bool davis = leg[0] || leg[1];
  DavisInputs d;
  if (davis) {
    d.mean_leg_length = leg[0] && leg[1] ? (*leg[0] + *leg[1]) / 2 : leg[0] ? *leg[0] : *leg[1];
    const double own_leg = leg[k].value_or(d.mean_leg_length);
    d.asis_trochanter = m_.asis_trochanter[k].value_or(plug_in_gait_asis_trochanter(own_leg, 1e-3));
    d.inter_asis = width;
    d.marker_radius = *marker_radius();
  }
  Path3 mid_rear(n_);
  for (std::size_t i = 0; i < n_; ++i) mid_rear[i] = pelvis_.rear(i);
  Path3 mid_asis(n_);
  for (std::size_t i = 0; i < n_; ++i) mid_asis[i] = (rasi[i] + lasi[i]) / 2;
  const double depth = mean_distance(mid_asis, mid_rear);
  const Eigen::Vector3d local =
      davis ? davis_hip(d, s, 1e-3) : harrington_hip(width, depth, s, 1e-3);
  Path3& p = path(s, Landmark::kHip);
  p = nan_path(n_);
  for (std::size_t i = 0; i < n_; ++i)
    p[i] = pelvis_frame(rasi[i], lasi[i], mid_rear[i]).to_lab(local);
  centre_[k][0] = true;
  origin(s, Landmark::kHip, "computed",
         davis ? "Davis et al. 1991 (Plug-in Gait): leg length, ASIS-trochanter distance, "
                 "inter-ASIS distance, marker radius"
               : "Harrington et al. 2007: pelvis width (ASIS to ASIS) and depth (mid-ASIS to "
                 "mid-PSIS or sacrum); no leg length given (the file's PROCESSING or "
                 "subject.measurements_m.leg_length)",
         pelvis_.names());
}

// The knee from the hip (thigh wand, KNE, knee width) or the ankle from the knee (TIB, ANK,
// ankle width) by the chord function; else the file's centre, else the lateral marker.
void Builder::knee_or_ankle(Side s, Landmark l) {
  const bool knee = l == Landmark::kKnee;
  const int k = static_cast<int>(s);
  if (const Found c = first_of(points_, (knee ? kKneeCentre : kAnkleCentre).of(s)); c.path) {
    path(s, l) = *c.path;
    origin(s, l, "file", knee ? "the lab's knee centre" : "the lab's ankle centre", {c.name});
    if (knee) centre_[k][1] = true;
    return;
  }
  const Found wand = first_of(points_, (knee ? kThighWand : kShankWand).of(s));
  const Found lateral = first_of(points_, marker_names(l, s));
  const auto width = knee ? m_.knee_width[k] : m_.ankle_width[k];
  const Path3& proximal = path(s, knee ? Landmark::kHip : Landmark::kKnee);
  if (!wand.path || !lateral.path || !width || !centre_[k][knee ? 0 : 1]) return from_table(s, l);
  const double offset = (*width + 2 * *marker_radius()) / 2;
  Path3& p = path(s, l);
  p = nan_path(n_);
  for (std::size_t i = 0; i < n_; ++i)
    if (const auto c = chord_joint_centre(proximal[i], (*wand.path)[i], (*lateral.path)[i], offset))
      p[i] = *c;
  if (knee) centre_[k][1] = true;
  origin(
      s, l, "computed",
      std::string("Plug-in Gait's chord function: ") + (knee ? "hip centre" : "knee centre") +
          ", " + wand.name + ", " + lateral.name + ", " + (knee ? "knee" : "ankle") +
          " width (the file's PROCESSING or SUBJECT, or subject.measurements_m) and marker radius",
      {wand.name, lateral.name});
}

void Builder::from_table(Side s, Landmark l) {
  const Found f = first_of(points_, marker_names(l, s));
  if (!f.path) return;
  path(s, l) = *f.path;
  origin(s, l, "marker", "the surface marker stands for it", {f.name});
}

void Builder::trunk() {
  if (const Found f = first_of(points_, marker_names(Landmark::kTrunkTop, Side::kRight)); f.path) {
    path(Side::kRight, Landmark::kTrunkTop) = *f.path;
    origin(Side::kRight, Landmark::kTrunkTop, "marker", "the trunk line: right hip to it",
           {f.name});
    return;
  }
  if (!pelvis_.complete()) return;
  out_.trunk_from_pelvis = true;
  out_.pelvis_up = nan_path(n_);
  for (std::size_t i = 0; i < n_; ++i)
    out_.pelvis_up[i] =
        pelvis_frame((*pelvis_.rasi.path)[i], (*pelvis_.lasi.path)[i], pelvis_.rear(i)).axes.col(2);
  origin(Side::kRight, Landmark::kTrunkTop, "computed",
         "no trunk marker: the trunk upright on average, turning with the pelvis' sagittal tilt",
         pelvis_.names());
}

// The set the names belong to, from the markers only one set has (keys ignore separators, so
// R.ASIS, R_ASIS and R ASIS are one name, RASIS, and RASI another): Plug-in Gait's thigh wand or
// the lab's centres; BTS' bars; Codamotion's wands on the femur and tibia (R.Ant.Fem.,
// R.Ant.Tib.); Motion Analysis' Helen Hayes wands (R.Thigh, R.Shank); Qualisys CAST's pelvis or
// trochanter; thigh and shank clusters (R.TH1, R.SH1: the Stanford set of OpenSim's Rajagopal
// et al. 2016 walk); else the naming style of the ASIS markers.
std::string recognised_set(const PointLookup& points) {
  const auto any = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (points(n)) return true;
    return false;
  };
  if (any({"RTHI", "LTHI", "RFEP", "RHJC"})) return "Plug-in Gait / Helen Hayes / CGM (lower body)";
  if (any({"r bar 1", "r knee 1"})) return "BTS Davis protocol (SMART)";
  if (any({"R.Ant.Fem.", "L.Ant.Fem.", "R.Ant.Tib.", "L.Ant.Tib."})) return "Codamotion gait wands";
  if (any({"R.Thigh", "L.Thigh", "R.Shank", "L.Shank"}))
    return "Helen Hayes (Motion Analysis names: R.ASIS, V.Sacral, R.Thigh, R.Shank)";
  if (any({"R_IAS", "R_FTC"})) return "Qualisys CAST";
  if (any({"R.TH1", "L.TH1", "R.SH1", "L.SH1"}))
    return "pelvis markers with thigh and shank clusters (R.TH1, R.SH1: the Stanford set of "
           "OpenSim's Rajagopal et al. 2016 walk)";
  if (any({"R.ASIS", "L.ASIS"})) return "pelvis and leg markers (R.ASIS names)";
  if (any({"REAS", "LEAS"})) return "pelvis and leg markers (MAC's French names: REAS, RCL, RML)";
  return "pelvis and leg markers (Helen Hayes names)";
}

ClinicalLandmarks Builder::build() {
  out_.recognised = recognised_set(points_);
  for (Side s : {Side::kRight, Side::kLeft}) {
    hip(s);
    knee_or_ankle(s, Landmark::kKnee);
    knee_or_ankle(s, Landmark::kAnkle);
    from_table(s, Landmark::kHeel);
    from_table(s, Landmark::kForefoot);
    // The shank runs from the knee centre to the ankle's: the knee stands for its top.
  }
  trunk();
  return std::move(out_);
}

}  // namespace

bool is_clinical_set(const PointLookup& points) {
  const Pelvis p = find_pelvis(points);
  return p.complete() || first_of(points, kHipCentre.right).path ||
         first_of(points, kHipCentre.left).path;
}

SubjectMeasurements given_or(const SubjectMeasurements& given, const SubjectMeasurements& file) {
  SubjectMeasurements m;
  for (int k = 0; k < 2; ++k) {
    m.leg_length[k] = given.leg_length[k] ? given.leg_length[k] : file.leg_length[k];
    m.knee_width[k] = given.knee_width[k] ? given.knee_width[k] : file.knee_width[k];
    m.ankle_width[k] = given.ankle_width[k] ? given.ankle_width[k] : file.ankle_width[k];
    m.asis_trochanter[k] =
        given.asis_trochanter[k] ? given.asis_trochanter[k] : file.asis_trochanter[k];
  }
  m.inter_asis = given.inter_asis ? given.inter_asis : file.inter_asis;
  m.marker_diameter = given.marker_diameter ? given.marker_diameter : file.marker_diameter;
  return m;
}

ClinicalLandmarks clinical_landmarks(const PointLookup& points, const SubjectMeasurements& m,
                                     std::size_t frames) {
  return Builder(points, m, frames).build();
}

}  // namespace og::api
