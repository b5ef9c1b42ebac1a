#include "plate_grf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/foot_positions.hpp"
#include "core/periodic_lowpass.hpp"

namespace og::api {
namespace {

constexpr double kContactN = 20;    // a plate is loaded above this (raw)
constexpr double kLoadedBw = 0.05;  // a filtered foot force counts from this (grf_plausibility)
constexpr int kMinGrid = 200, kMaxGrid = 1000;  // filter grid intervals over the stride

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

const char* side_name(Side s) { return s == Side::kRight ? "right" : "left"; }

// A loaded interval of one plate: samples first..last of the file.
struct Contact {
  std::size_t plate, first, last;
};

std::vector<Contact> contacts_in(const PlateGrfInput& in, double t0, double t1) {
  // A sample within a microsecond of the stride's edge is on it: clocks made from a rate stored
  // as a float (a C3D's) put the heel strike's sample that far from the event's time.
  constexpr double kClockTolerance = 1e-6;
  t0 -= kClockTolerance, t1 += kClockTolerance;
  std::vector<Contact> out;
  for (std::size_t p = 0; p < in.plates.size(); ++p) {
    const auto& fy = in.plates[p].fy_n;
    std::optional<std::size_t> open;
    for (std::size_t i = 0; i <= in.time_s.size(); ++i) {
      const bool loaded =
          i < in.time_s.size() && in.time_s[i] >= t0 && in.time_s[i] <= t1 && fy[i] > kContactN;
      if (loaded && !open) open = i;
      if (!loaded && open) out.push_back({p, *open, i - 1}), open.reset();
    }
  }
  return out;
}

// The foot's centre on the floor, midway between its heel and toe.
double foot_centre_x(const Body& body, const KinematicSample& ks, Side side) {
  const FootPositions f = foot_positions(body, ks, side);
  return 0.5 * (f.heel_m.x() + f.toe_m.x());
}

// A plate named for a foot (l_ground_force, ground_force_r, ...): the foot its name says.
std::optional<Side> foot_in_name(const std::string& stem) {
  if (stem.starts_with("r_") || stem.ends_with("_r")) return Side::kRight;
  if (stem.starts_with("l_") || stem.ends_with("_l")) return Side::kLeft;
  return std::nullopt;
}

void check_mapping(const PlateGrfInput& in) {
  if (in.plate_to_foot.empty()) return;
  std::string names;
  for (const auto& p : in.plates) {
    names += (names.empty() ? "" : ", ") + p.name;
    if (!in.plate_to_foot.contains(p.name))
      throw RequestError("invalid_value", "grf.plate_to_foot",
                         "'grf.plate_to_foot' does not map the file's plate '" + p.name +
                             "': map every plate to right, left or none");
  }
  for (const auto& mapped : in.plate_to_foot) {
    const std::string& name = mapped.first;
    if (std::none_of(in.plates.begin(), in.plates.end(),
                     [&](const PlateSeries& p) { return p.name == name; }))
      throw RequestError("invalid_value", "grf.plate_to_foot." + name,
                         "the file has no plate '" + name + "' (its plates: " + names + ")");
  }
}

// Who gets one contact, and why.
PlateAssignment assign(const PlateGrfInput& in, const Contact& c, const GaitKinematics& kin,
                       const Body& body, double t0) {
  const PlateSeries& plate = in.plates[c.plate];
  PlateAssignment a;
  a.plate = plate.name;
  a.start_s = std::max(0.0, in.time_s[c.first] - t0);  // within the clock tolerance: 0
  a.end_s = in.time_s[c.last] - t0;
  std::array<double, 2> distance{};
  for (std::size_t i = c.first; i <= c.last; ++i) {
    const KinematicSample ks = kin.at(in.time_s[i] - t0);
    for (Side side : {Side::kRight, Side::kLeft})
      distance[static_cast<int>(side)] +=
          std::abs(plate.cop_x_m[i] - foot_centre_x(body, ks, side)) /
          static_cast<double>(c.last - c.first + 1);
  }
  if (const auto it = in.plate_to_foot.find(plate.name); it != in.plate_to_foot.end()) {
    a.foot = it->second;
    a.decided_by = "given";
  } else {
    a.foot = distance[0] <= distance[1] ? Side::kRight : Side::kLeft;
    a.decided_by = "nearest_foot";
  }
  if (a.foot) a.mean_distance_m = distance[static_cast<int>(*a.foot)];
  return a;
}

// Linear interpolation within a contact's samples; zero outside it.
double within(const std::vector<double>& t, const std::vector<double>& x, const Contact& c,
              double q) {
  if (q < t[c.first] || q > t[c.last]) return 0;
  if (c.first == c.last) return x[c.first];
  const auto it = std::upper_bound(t.begin() + static_cast<long>(c.first),
                                   t.begin() + static_cast<long>(c.last) + 1, q);
  const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(it - t.begin()), c.last);
  const std::size_t i = j - 1;
  const double u = (q - t[i]) / (t[j] - t[i]);
  return x[i] + u * (x[j] - x[i]);
}

// One foot's force and first moments of its CoP, summed over its contacts, filtered, then the
// CoP relative to the model's ankle, on the stride's clock.
MeasuredFoot foot_series(const PlateGrfInput& in, const std::vector<Contact>& mine,
                         const GaitKinematics& kin, const Body& body, Side side, double t0,
                         double cutoff_hz, int grid) {
  const double stride = kin.events().stride_time_s;
  std::array<std::vector<double>, 4> raw;  // fx, fy, fy * px, fy * py
  for (auto& r : raw) r.assign(grid + 1, 0.0);
  for (int k = 0; k <= grid; ++k) {
    const double t = t0 + stride * k / grid;
    for (const Contact& c : mine) {
      const PlateSeries& p = in.plates[c.plate];
      const double fy = within(in.time_s, p.fy_n, c, t);
      raw[0][k] += within(in.time_s, p.fx_n, c, t);
      raw[1][k] += fy;
      raw[2][k] += fy * within(in.time_s, p.cop_x_m, c, t);
      raw[3][k] += fy * within(in.time_s, p.cop_y_m, c, t);
    }
  }
  std::vector<PeriodicSignal> filtered;
  for (const auto& r : raw) filtered.emplace_back(r, stride, cutoff_hz);
  MeasuredFoot g;
  const double loaded_n = kLoadedBw * body.mass_kg * kGravity;
  for (int k = 0; k <= grid; ++k) {
    const double t = stride * k / grid;
    const double fy = filtered[1].at(t).value;
    g.time_s.push_back(t);
    if (!(fy > loaded_n)) {
      for (auto* v : {&g.fx_n, &g.fy_n, &g.cop_rel_ankle_x_m, &g.cop_rel_ankle_y_m})
        v->push_back(std::nan(""));
      continue;
    }
    const Vec2 ankle = foot_positions(body, kin.at(t), side).ankle_m;
    g.fx_n.push_back(filtered[0].at(t).value);
    g.fy_n.push_back(fy);
    g.cop_rel_ankle_x_m.push_back(filtered[2].at(t).value / fy - ankle.x());
    g.cop_rel_ankle_y_m.push_back(filtered[3].at(t).value / fy - ankle.y());
  }
  return g;
}

// Which plates a foot's series came from, whether the mapping put them there, and so the field a
// finding about them names: the mapping's, or the file's.
void name_origin(MeasuredFoot& foot, Side side, const std::vector<PlateAssignment>& contacts,
                 const std::string& file_field) {
  std::string plates;
  bool given = false;
  for (const auto& c : contacts)
    if (c.foot == side && plates.find("'" + c.plate + "'") == std::string::npos) {
      plates += (plates.empty() ? "plate '" : ", '") + c.plate + "'";
      given = given || c.decided_by == "given";
    }
  foot.origin =
      plates + " (" + side_name(side) + " foot, " + (given ? "given" : "nearest foot") + ")";
  foot.fx_field = foot.fy_field = foot.cop_field = given ? "grf.plate_to_foot" : file_field;
  foot.refusal_hint =
      ". For a force-plate file: are px and py in metres, in the kinematics' lab frame, and is "
      "the plate under this foot?";
}

}  // namespace

FeetFromPlates grf_from_plates(const PlateGrfInput& in, const GaitKinematics& kin, const Body& body,
                               double stride_start_s, double cutoff_hz) {
  check_mapping(in);
  if (!kin.at(0).has_hip)
    throw RequestError("grf_needs_hip_path", in.field,
                       "a force-plate file is in lab coordinates, so the kinematics must say where "
                       "the subject is in the lab: give the hip path (pelvis_tx and pelvis_ty in "
                       "a .mot, hip_x_m and hip_y_m in a CSV, or hip_position_m)",
                       ErrorKind::kUnprocessable);
  const double stride = kin.events().stride_time_s;
  const double t0 = stride_start_s, t1 = stride_start_s + stride;
  FeetFromPlates out;
  if (in.time_s.back() < t0 || in.time_s.front() > t1)
    throw RequestError("grf_outside_stride", in.field,
                       "the file's times (" + fmt(in.time_s.front()) + " to " +
                           fmt(in.time_s.back()) + " s) do not overlap the analysed stride (" +
                           fmt(t0) + " to " + fmt(t1) +
                           " s in the kinematics' time): both files must share one clock",
                       ErrorKind::kUnprocessable);
  if (in.time_s.front() > t0 + 1e-6 || in.time_s.back() < t1 - 1e-6)
    out.warnings.push_back({"grf_partial",
                            "the force-plate file covers " + fmt(in.time_s.front()) + " to " +
                                fmt(in.time_s.back()) + " s, not the whole analysed stride (" +
                                fmt(t0) + " to " + fmt(t1) +
                                " s): outside it the feet are solved from the kinematics",
                            in.field});
  const auto contacts = contacts_in(in, t0, t1);
  std::array<std::vector<Contact>, 2> per_foot;
  for (const Contact& c : contacts) {
    PlateAssignment a = assign(in, c, kin, body, t0);
    const auto named = foot_in_name(a.plate);
    if (named && a.foot && *named != *a.foot && a.decided_by == "nearest_foot")
      out.warnings.push_back({"plate_name_disagrees",
                              "plate '" + a.plate + "' is named for the " + side_name(*named) +
                                  " foot, but its centre of pressure from " + fmt(a.start_s) +
                                  " to " + fmt(a.end_s) + " s lies nearest the " +
                                  side_name(*a.foot) +
                                  " foot: map it in grf.plate_to_foot if the name is right",
                              "grf.plate_to_foot"});
    if (a.foot) per_foot[static_cast<int>(*a.foot)].push_back(c);
    out.contacts.push_back(std::move(a));
  }
  if (contacts.empty())
    out.warnings.push_back({"grf_no_contact",
                            "no plate carries more than 20 N within the analysed stride: the "
                            "feet are solved from the kinematics alone",
                            in.field});
  std::size_t in_stride = 0;
  for (double t : in.time_s) in_stride += t >= t0 && t <= t1;
  const int grid = std::clamp(static_cast<int>(in_stride), kMinGrid, kMaxGrid);
  for (Side side : {Side::kRight, Side::kLeft}) {
    const auto& mine = per_foot[static_cast<int>(side)];
    if (mine.empty()) continue;
    MeasuredFoot foot = foot_series(in, mine, kin, body, side, t0, cutoff_hz, grid);
    name_origin(foot, side, out.contacts, in.field);
    out.feet.foot[static_cast<int>(side)] = std::move(foot);
  }
  return out;
}

std::optional<Warning> pelvis_origin_warning(const KinematicsInput& kinematics,
                                             const std::optional<HipCentrePlacement>& hips) {
  if (kinematics.convention_used.empty() || kinematics.hip_x_m.empty()) return std::nullopt;
  if (hips && hips->source == "osim") return std::nullopt;
  if (!hips)
    return Warning{"hip_from_pelvis_origin",
                   "the force plates' centres of pressure were placed relative to ankles hung from "
                   "the .mot's pelvis_tx/pelvis_ty, taken as the hip joint centre",
                   "grf.text"};
  char offset[96];
  std::snprintf(offset, sizeof offset, "(%.3f, %.3f) m", hips->right_m.x(), hips->right_m.y());
  return Warning{"hip_from_pelvis_origin",
                 "the .mot's pelvis_tx/pelvis_ty is OpenSim's pelvis origin, not the hip joint "
                 "centre: the centres the plates' centres of pressure are placed against were put "
                 "at the " +
                     hips->source.substr(0, hips->source.find('_')) +
                     " family's generic hip offset scaled by the stated height, " + offset +
                     " in the pelvis frame, not at the lab's own; send the lab's scaled model "
                     "(model: {format: osim, text}) for its own hip centre and segments",
                 "grf.text"};
}

}  // namespace og::api
