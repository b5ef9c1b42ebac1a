#include "c3d_input.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "marker_set.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr std::size_t kMinFrames = 20;
constexpr double kMaxPositionM = 1e4, kMaxForceN = 1e5;
constexpr double kLoadedN = 20;  // a plate carries someone above this (as plate_grf counts)

[[noreturn]] void fail(const std::string& field, const std::string& message,
                       const std::string& code = "invalid_c3d") {
  throw RequestError(code, field, "C3D file: " + message, ErrorKind::kUnprocessable);
}

double metres_per_unit(const std::string& units, const std::string& field) {
  if (units == "mm") return 1e-3;
  if (units == "cm") return 1e-2;
  if (units == "m") return 1.0;
  fail(field, "POINT:UNITS is '" + units + "'; mm, cm or m are read");
}

// "Subject:RHEE" -> "RHEE" (Vicon Nexus prefixes labels with the subject's name).
std::string bare(const std::string& label) {
  const auto colon = label.rfind(':');
  return colon == std::string::npos ? label : label.substr(colon + 1);
}

Eigen::Vector3d point(const C3dFile& f, std::size_t frame, std::size_t p) {
  const auto& xyz = f.points[frame * f.point_labels.size() + p];
  return {xyz[0], xyz[1], xyz[2]};
}

const char* kAxisNames[] = {"X", "Y", "Z"};

// Mean over the frames of b - a (file units).
Eigen::Vector3d mean_offset(const C3dFile& f, std::size_t a, std::size_t b) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < f.frames; ++i) sum += point(f, i, b) - point(f, i, a);
  return sum / static_cast<double>(f.frames);
}

// The largest component of v among `allowed` axes: its index and sign.
std::pair<int, double> dominant(const Eigen::Vector3d& v, std::initializer_list<int> allowed) {
  int best = *allowed.begin();
  for (int a : allowed)
    if (std::abs(v[a]) > std::abs(v[best])) best = a;
  return {best, v[best] < 0 ? -1.0 : 1.0};
}

LabAxes find_axes(const C3dFile& f, const std::map<Landmark, std::size_t>& right,
                  const std::map<Landmark, std::size_t>& left, const std::string& field) {
  const auto& side = right.contains(Landmark::kHeel) ? right : left;
  for (Landmark l : {Landmark::kHip, Landmark::kHeel, Landmark::kForefoot})
    if (!side.contains(l))
      fail(field,
           std::string("no marker for the ") + landmark_name(l) +
               " (the lab's up and forward axes are found from the hip, heel and forefoot)",
           "missing_column");
  const Eigen::Vector3d up = mean_offset(f, side.at(Landmark::kHeel), side.at(Landmark::kHip));
  LabAxes axes;
  std::tie(axes.up, axes.up_sign) = dominant(up, {0, 1, 2});
  for (int a = 0; a < 3; ++a)
    if (a != axes.up && !(std::abs(up[a]) < 0.5 * std::abs(up[axes.up])))
      fail(field, "cannot tell the lab's up axis: the hip lies above the heel by " +
                      text::num(up[0]) + ", " + text::num(up[1]) + ", " + text::num(up[2]) +
                      " (X, Y, Z, point units) on average");
  const Eigen::Vector3d ahead =
      mean_offset(f, side.at(Landmark::kHeel), side.at(Landmark::kForefoot));
  const int others[2] = {(axes.up + 1) % 3, (axes.up + 2) % 3};
  std::tie(axes.forward, axes.forward_sign) = dominant(ahead, {others[0], others[1]});
  if (std::abs(ahead[axes.forward]) == 0)
    fail(field, "cannot tell the walking direction: the forefoot is not ahead of the heel");
  return axes;
}

const C3dParameter& plate_parameter(const C3dFile& f, const std::string& name,
                                    const std::string& field) {
  const C3dParameter* p = f.parameter("FORCE_PLATFORM:" + name);
  if (!p)
    fail(field, "no FORCE_PLATFORM:" + name + ": the force plates cannot be read",
         "missing_column");
  return *p;
}

// FORCE_PLATFORM:`name`'s values, checked finite and enough for `plates` plates.
const std::vector<double>& plate_values(const C3dFile& f, const std::string& name,
                                        std::size_t per_plate, std::size_t plates,
                                        const std::string& field) {
  const auto& p = plate_parameter(f, name, field);
  if (p.numbers.size() < per_plate * plates)
    fail(field, "FORCE_PLATFORM:" + name + " has " + std::to_string(p.numbers.size()) +
                    " values; " + std::to_string(plates) + " plates (FORCE_PLATFORM:USED) need " +
                    std::to_string(per_plate * plates));
  for (std::size_t i = 0; i < per_plate * plates; ++i)
    if (!std::isfinite(p.numbers[i]))
      fail(field, "FORCE_PLATFORM:" + name + " value " + std::to_string(i + 1) +
                      " is not a finite number");
  return p.numbers;
}

// FORCE_PLATFORM's parameters every plate type has.
struct PlateParameters {
  std::size_t count = 0, channels_per_plate = 0;
  std::vector<double> type, corners, origins, channel;
};

PlateParameters plate_parameters(const C3dFile& f, const std::string& field) {
  const auto& used = plate_parameter(f, "USED", field);
  const double count = used.numbers.empty() ? 0 : used.numbers[0];
  if (!(count >= 1 && count <= 255))
    fail(field,
         "FORCE_PLATFORM:USED is " + text::num(count) + ": the file has no force plates to read",
         "missing_column");
  PlateParameters pp;
  pp.count = static_cast<std::size_t>(count);
  pp.type = plate_values(f, "TYPE", 1, pp.count, field);
  pp.corners = plate_values(f, "CORNERS", 12, pp.count, field);
  pp.origins = plate_values(f, "ORIGIN", 3, pp.count, field);
  const auto& channel = plate_parameter(f, "CHANNEL", field);
  pp.channels_per_plate = channel.dims.empty() ? channel.numbers.size() : channel.dims[0];
  if (pp.channels_per_plate < 6)
    fail(field, "FORCE_PLATFORM:CHANNEL lists " + std::to_string(pp.channels_per_plate) +
                    " channels per plate; types 2 and 4 have 6");
  pp.channel = plate_values(f, "CHANNEL", pp.channels_per_plate, pp.count, field);
  return pp;
}

// One plate's reading of the analog data: its six channels, their scaling to N and N·m, and the
// plate's placement in the lab (point units converted to m).
struct PlateReader {
  std::string name, of;  // "plate_1"; " of plate_1 (FORCE_PLATFORM entry 1)" for messages
  std::size_t channel[6] = {};
  Eigen::Matrix<double, 6, 6> calibration = Eigen::Matrix<double, 6, 6>::Identity();
  double moment_to_nm = 1;
  Eigen::Matrix3d rotation;  // plate axes -> lab axes
  Eigen::Vector3d centre, origin;
};

// Forces in N; moments in N·m (ANALOG:UNITS; unstated: N times the point unit).
void read_channels(const C3dFile& f, const PlateParameters& pp, std::size_t k, double to_m,
                   const std::string& field, PlateReader& r) {
  const std::size_t channels = f.analog_labels.size();
  for (int c = 0; c < 6; ++c) {
    const double v = pp.channel[pp.channels_per_plate * k + c];
    if (v < 1 || v > static_cast<double>(channels) || v != std::floor(v))
      fail(field, "FORCE_PLATFORM:CHANNEL" + r.of + " names analog channel " + text::num(v) +
                      "; the file has channels 1 to " + std::to_string(channels));
    r.channel[c] = static_cast<std::size_t>(v) - 1;
  }
  r.moment_to_nm = to_m;
  for (int c = 0; c < 6; ++c) {
    const std::string u = f.analog_units[r.channel[c]];
    const std::string label = "analog channel " + std::to_string(r.channel[c] + 1) + " ('" +
                              f.analog_labels[r.channel[c]] + "')" + r.of;
    if (c < 3 && !u.empty() && u != "N")
      fail(field, label + " is in '" + u + "'; a force channel in N is read");
    if (c >= 3 && !u.empty()) {
      if (u == "Nmm" || u == "N.mm" || u == "N*mm")
        r.moment_to_nm = 1e-3;
      else if (u == "Nm" || u == "N.m" || u == "N*m")
        r.moment_to_nm = 1.0;
      else
        fail(field, label + " is in '" + u + "'; a moment channel in Nmm or Nm is read");
    }
  }
}

// The plate's axes from its corners (numbered +x+y, -x+y, -x-y, +x-y in its own frame).
void read_placement(const PlateParameters& pp, std::size_t k, double to_m, const std::string& field,
                    PlateReader& r) {
  Eigen::Vector3d c[4];
  for (int i = 0; i < 4; ++i)
    c[i] = Eigen::Vector3d(pp.corners[12 * k + 3 * i], pp.corners[12 * k + 3 * i + 1],
                           pp.corners[12 * k + 3 * i + 2]) *
           to_m;
  Eigen::Vector3d x = c[0] - c[1], y = c[0] - c[3];
  Eigen::Vector3d z = x.cross(y);
  if (!(x.norm() > 1e-3 && y.norm() > 1e-3 && z.norm() > 1e-6))
    fail(field, "FORCE_PLATFORM:CORNERS" + r.of + " do not span a plate");
  z.normalize();
  x.normalize();
  y = z.cross(x);
  r.rotation << x, y, z;
  r.centre = (c[0] + c[1] + c[2] + c[3]) / 4;
  r.origin = Eigen::Vector3d(pp.origins[3 * k], pp.origins[3 * k + 1], pp.origins[3 * k + 2]);
  r.origin *= to_m;
  if (r.origin.z() > 0) r.origin = -r.origin;
}

PlateReader plate_reader(const C3dFile& f, const PlateParameters& pp, std::size_t k,
                         const std::string& field) {
  PlateReader r;
  r.name = "plate_" + std::to_string(k + 1);
  r.of = " of " + r.name + " (FORCE_PLATFORM entry " + std::to_string(k + 1) + ")";
  const double type = pp.type[k];
  if (type != 2 && type != 4)
    fail(field, "FORCE_PLATFORM:TYPE" + r.of + " is " + text::num(type) +
                    "; types 2 and 4 (Fx, Fy, Fz, Mx, My, Mz) are read");
  if (type == 4) {
    const auto& m = plate_values(f, "CAL_MATRIX", 36, pp.count, field);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) r.calibration(i, j) = m[36 * k + 6 * j + i];
  }
  const double to_m = metres_per_unit(f.point_units, field);
  read_channels(f, pp, k, to_m, field, r);
  read_placement(pp, k, to_m, field, r);
  return r;
}

// The plate's force on the body and its CoP, projected on the sagittal axes, at every analog
// sample; a plate pulling down throughout its loaded samples is reversed, with a warning.
PlateSeries plate_series(const C3dFile& f, const PlateReader& r, const LabAxes& axes,
                         const std::string& field, std::vector<Warning>& warnings) {
  const Eigen::Vector3d fwd = axes.forward_sign * Eigen::Vector3d::Unit(axes.forward);
  const Eigen::Vector3d up = axes.up_sign * Eigen::Vector3d::Unit(axes.up);
  const std::size_t channels = f.analog_labels.size();
  const std::size_t samples = f.frames * f.analog_per_frame;
  PlateSeries p{r.name, {}, {}, {}, {}};
  double vertical_sum = 0;
  for (std::size_t s = 0; s < samples; ++s) {
    Eigen::Matrix<double, 6, 1> raw;
    for (int i = 0; i < 6; ++i) {
      raw[i] = f.analogs[s * channels + r.channel[i]];
      if (!std::isfinite(raw[i]))
        fail(field, "analog channel " + std::to_string(r.channel[i] + 1) + " ('" +
                        f.analog_labels[r.channel[i]] + "')" + r.of +
                        " is not a number at sample " + std::to_string(s + 1));
    }
    raw = r.calibration * raw;
    const Eigen::Vector3d force = raw.head<3>();
    const Eigen::Vector3d moment = raw.tail<3>() * r.moment_to_nm + force.cross(r.origin);
    if (force.cwiseAbs().maxCoeff() > kMaxForceN)
      fail(field, "analog sample " + std::to_string(s + 1) + r.of + ": a force of " +
                      text::num(force.cwiseAbs().maxCoeff()) +
                      " N (beyond 100 kN): check ANALOG:SCALE and ANALOG:OFFSET");
    // Unloaded, the CoP is undefined; the plate's centre stands in (its weight there is ~0).
    const Eigen::Vector3d cop_plate =
        std::abs(force.z()) > 1.0
            ? Eigen::Vector3d(-moment.y() / force.z(), moment.x() / force.z(), 0)
            : Eigen::Vector3d::Zero();
    const Eigen::Vector3d on_body = -(r.rotation * force);
    const Eigen::Vector3d cop = r.rotation * cop_plate + r.centre;
    p.fx_n.push_back(on_body.dot(fwd));
    p.fy_n.push_back(on_body.dot(up));
    const bool far = cop.cwiseAbs().maxCoeff() > kMaxPositionM;
    p.cop_x_m.push_back(far ? r.centre.dot(fwd) : cop.dot(fwd));
    p.cop_y_m.push_back(far ? r.centre.dot(up) : cop.dot(up));
    if (on_body.norm() > kLoadedN) vertical_sum += p.fy_n.back();
  }
  if (vertical_sum < 0) {
    for (auto* v : {&p.fx_n, &p.fy_n})
      for (double& x : *v) x = -x;
    warnings.push_back(
        {"plate_force_reversed",
         r.name + "'s channels give a downward force on the body while loaded: taken as the "
                  "ground's force already (the sign reversed); the centre of pressure does not "
                  "depend on it",
         field});
  }
  return p;
}

}  // namespace

std::string LabAxes::text() const {
  return std::string("forward ") + (forward_sign < 0 ? "-" : "+") + kAxisNames[forward] + ", up " +
         (up_sign < 0 ? "-" : "+") + kAxisNames[up];
}

C3dMarkers markers_from_c3d(const C3dFile& f, const std::string& field) {
  if (f.point_labels.empty()) fail(field, "no points (POINT:USED is 0)", "missing_column");
  const double scale = metres_per_unit(f.point_units, field);
  std::map<std::string, std::size_t> index;  // bare label -> point (the first of a name)
  for (std::size_t p = 0; p < f.point_labels.size(); ++p) index.emplace(bare(f.point_labels[p]), p);
  // Per side and landmark, the first of its names the file has: the marker .trc reading uses.
  std::map<Landmark, std::size_t> used[2];
  std::vector<bool> taken(f.point_labels.size(), false);
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      for (const std::string& name : marker_names(static_cast<Landmark>(l), side))
        if (const auto it = index.find(name); it != index.end()) {
          used[static_cast<int>(side)][static_cast<Landmark>(l)] = it->second;
          taken[it->second] = true;
          break;
        }
  C3dMarkers out;
  for (std::size_t p = 0; p < taken.size(); ++p)
    if (!taken[p]) out.ignored_labels.push_back(f.point_labels[p]);
  if (f.frames < kMinFrames)
    throw RequestError("too_few_samples", field,
                       "C3D file: " + std::to_string(f.frames) + " frames; at least " +
                           std::to_string(kMinFrames) + " are needed",
                       ErrorKind::kUnprocessable);
  for (std::size_t p = 0; p < taken.size(); ++p) {
    if (!taken[p]) continue;
    for (std::size_t i = 0; i < f.frames; ++i) {
      const Eigen::Vector3d x = point(f, i, p);
      const std::string marker = "marker '" + f.point_labels[p] + "' (point " +
                                 std::to_string(p + 1) + ") at frame " +
                                 std::to_string(f.first_frame + static_cast<long>(i));
      if (!x.allFinite())
        fail(field, marker + " has no position (a gap, or marked invalid): fill gaps first");
      if (x.cwiseAbs().maxCoeff() * scale > kMaxPositionM)
        fail(field, marker + " lies beyond 10 km: check POINT:UNITS and POINT:SCALE");
    }
  }
  out.axes = find_axes(f, used[0], used[1], field);
  for (std::size_t i = 0; i < f.frames; ++i)
    out.markers.time_s.push_back((f.first_frame - 1 + static_cast<double>(i)) / f.point_rate_hz);
  for (std::size_t p = 0; p < taken.size(); ++p) {
    if (!taken[p]) continue;
    auto& path = out.markers.xy_m[bare(f.point_labels[p])];
    for (std::size_t i = 0; i < f.frames; ++i) {
      const Eigen::Vector3d x = point(f, i, p) * scale;
      path.emplace_back(out.axes.forward_sign * x[out.axes.forward],
                        out.axes.up_sign * x[out.axes.up]);
    }
  }
  return out;
}

PlateGrfInput plates_from_c3d(const C3dFile& f, const LabAxes& axes, const std::string& field) {
  const PlateParameters pp = plate_parameters(f, field);
  const std::size_t samples = f.frames * f.analog_per_frame;
  if (samples < kMinFrames)
    fail(field,
         std::to_string(samples) + " analog samples; the force plates need at least " +
             std::to_string(kMinFrames),
         "too_few_samples");
  PlateGrfInput g;
  g.field = field;
  for (std::size_t s = 0; s < samples; ++s)
    g.time_s.push_back((f.first_frame - 1) / f.point_rate_hz +
                       static_cast<double>(s) / f.analog_rate_hz);
  std::vector<bool> used_channel(f.analog_labels.size(), false);
  for (std::size_t k = 0; k < pp.count; ++k) {
    const PlateReader reader = plate_reader(f, pp, k, field);
    for (std::size_t c : reader.channel) used_channel[c] = true;
    g.plates.push_back(plate_series(f, reader, axes, field, g.warnings));
  }
  for (std::size_t c = 0; c < used_channel.size(); ++c)
    if (!used_channel[c]) g.ignored_columns.push_back(f.analog_labels[c]);
  return g;
}

}  // namespace og::api
