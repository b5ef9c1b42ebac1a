#include "c3d_input.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "c3d_plate_zero.hpp"
#include "plate_sign.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr std::size_t kMinFrames = 20;
constexpr double kMaxPositionM = 1e4, kMaxForceN = 1e5;  // positions: the plates' CoP

[[noreturn]] void fail(const std::string& field, const std::string& message,
                       const std::string& code = "invalid_c3d") {
  throw RequestError(code, field, "C3D file: " + message, ErrorKind::kUnprocessable);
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
                    " channels per plate; plate types 1, 2 and 4 have 6, type 3 has 8");
  pp.channel = plate_values(f, "CHANNEL", pp.channels_per_plate, pp.count, field);
  return pp;
}

// One plate's reading of the analog data: its channels, their scaling to N, N·m and m, and the
// plate's placement in the lab (point units converted to m).
//   type 1: Fx, Fy, Fz, CoPx, CoPy, Tz (the centre of pressure measured, plate axes);
//   type 2: Fx, Fy, Fz, Mx, My, Mz; type 4: the same through its CAL_MATRIX;
//   type 3 (Kistler): Fx12, Fx34, Fy14, Fy23, Fz1, Fz2, Fz3, Fz4, its sensors at (±a, ±b) from
//   ORIGIN (a, b, az0), the centre of pressure corrected by FORCE_PLATFORM:FPCOPPOLY when given.
struct PlateReader {
  std::string name, of;  // "plate_1"; " of plate_1 (FORCE_PLATFORM entry 1)" for messages
  int type = 2;
  std::vector<std::size_t> channel;  // 0-based analog channels
  Eigen::Matrix<double, 6, 6> calibration = Eigen::Matrix<double, 6, 6>::Identity();
  double moment_to_nm = 1, cop_to_m = 1, to_m = 1;
  std::string moment_units;      // as the file labels them ("" unstated)
  std::string unit_note;         // a channel unit label not read as such, for the warning
  std::vector<double> cop_poly;  // type 3: 12 FPCOPPOLY coefficients (point units), or empty
  Eigen::Matrix3d rotation;      // plate axes -> lab axes
  Eigen::Vector3d centre, origin;
  Eigen::Vector2d half_size;  // the surface's half length and width along its axes, m
  std::vector<double> zero;   // each channel's zero offset, subtracted (empty: none removed)
};

bool unit_is(const std::string& u, std::initializer_list<const char*> names) {
  std::string l = u;
  for (char& c : l)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return l == n; });
}

// A channel's ANALOG:UNITS as a factor to N, N·m or m ("" unstated: N, N times the point unit
// and the point unit); 0 when the label is none of the ones read.
double unit_factor(const std::string& u, char kind, double to_m) {
  if (u.empty()) return kind == 'F' ? 1 : to_m;
  if (kind == 'F') return unit_is(u, {"n", "nt", "newton", "newtons"}) ? 1 : 0;
  if (kind == 'M') {
    if (unit_is(u, {"nmm", "n.mm", "n*mm", "n-mm", "n mm", "ntmm", "nt.mm"})) return 1e-3;
    if (unit_is(u, {"nm", "n.m", "n*m", "n-m", "n m", "ntm", "nt.m"})) return 1;
    return 0;
  }
  return unit_is(u, {"mm"}) ? 1e-3 : unit_is(u, {"cm"}) ? 1e-2 : unit_is(u, {"m"}) ? 1 : 0;
}

void read_channels(const C3dFile& f, const PlateParameters& pp, std::size_t k,
                   const std::string& field, PlateReader& r) {
  const std::size_t channels = f.analog_labels.size(), n = r.type == 3 ? 8 : 6;
  if (pp.channels_per_plate < n)
    fail(field, "FORCE_PLATFORM:CHANNEL lists " + std::to_string(pp.channels_per_plate) +
                    " channels per plate; type 3" + r.of + " has 8");
  // What each channel holds: F force, M moment, P position (type 1's centre of pressure).
  const std::string kinds = r.type == 3 ? "FFFFFFFF" : r.type == 1 ? "FFFPPM" : "FFFMMM";
  r.moment_to_nm = r.cop_to_m = -1;
  for (std::size_t c = 0; c < n; ++c) {
    const double v = pp.channel[pp.channels_per_plate * k + c];
    if (v < 1 || v > static_cast<double>(channels) || v != std::floor(v))
      fail(field, "FORCE_PLATFORM:CHANNEL" + r.of + " names analog channel " + text::num(v) +
                      "; the file has channels 1 to " + std::to_string(channels));
    const std::size_t ch = static_cast<std::size_t>(v) - 1;
    const auto& unscaled = f.channels_without_scale;
    if (std::find(unscaled.begin(), unscaled.end(), ch) != unscaled.end())
      fail(field, "analog channel " + std::to_string(ch + 1) + " ('" + f.analog_labels[ch] + "')" +
                      r.of + " has no ANALOG:SCALE or ANALOG:OFFSET value (the file " +
                      "lists fewer than ANALOG:USED): its force cannot be scaled");
    r.channel.push_back(ch);
    const std::string& u = f.analog_units[ch];
    const double factor = unit_factor(u, kinds[c], r.to_m);
    const char* what = kinds[c] == 'F'   ? "a force channel in N"
                       : kinds[c] == 'M' ? "a moment channel in N·mm or N·m"
                                         : "a centre-of-pressure channel in mm, cm or m";
    // Labs label calibrated channels 'V', 'mV' or 'ADC' as often as not (ANALOG:SCALE has made
    // them N already): such a label is read as unstated, as ezc3d and most readers do, and
    // said; the centre of pressure's check on the plate then catches a wrong scale.
    if (factor == 0 && r.unit_note.empty())
      r.unit_note = "analog channel " + std::to_string(ch + 1) + " ('" + f.analog_labels[ch] +
                    "') is labelled '" + u + "' where " + what + " is read";
    const double used = factor != 0 ? factor : unit_factor("", kinds[c], r.to_m);
    if (kinds[c] == 'M') r.moment_to_nm = used, r.moment_units = u;
    if (kinds[c] == 'P') r.cop_to_m = used;
  }
}

// The plate's axes from its corners (numbered +x+y, -x+y, -x-y, +x-y in its own frame).
void read_placement(const PlateParameters& pp, std::size_t k, const std::string& field,
                    PlateReader& r) {
  Eigen::Vector3d c[4];
  for (int i = 0; i < 4; ++i)
    c[i] = Eigen::Vector3d(pp.corners[12 * k + 3 * i], pp.corners[12 * k + 3 * i + 1],
                           pp.corners[12 * k + 3 * i + 2]) *
           r.to_m;
  Eigen::Vector3d x = c[0] - c[1], y = c[0] - c[3];
  Eigen::Vector3d z = x.cross(y);
  if (!(x.norm() > 1e-3 && y.norm() > 1e-3 && z.norm() > 1e-6))
    fail(field, "FORCE_PLATFORM:CORNERS" + r.of + " do not span a plate");
  r.half_size = {x.norm() / 2, y.norm() / 2};
  z.normalize();
  x.normalize();
  y = z.cross(x);
  r.rotation << x, y, z;
  r.centre = (c[0] + c[1] + c[2] + c[3]) / 4;
  r.origin = Eigen::Vector3d(pp.origins[3 * k], pp.origins[3 * k + 1], pp.origins[3 * k + 2]);
  r.origin *= r.to_m;
  if (r.origin.z() > 0) r.origin = -r.origin;
}

PlateReader plate_reader(const C3dFile& f, const PlateParameters& pp, std::size_t k,
                         const std::string& field) {
  PlateReader r;
  r.name = "plate_" + std::to_string(k + 1);
  r.of = " of " + r.name + " (FORCE_PLATFORM entry " + std::to_string(k + 1) + ")";
  const double type = pp.type[k];
  if (type != 1 && type != 2 && type != 3 && type != 4)
    fail(field, "FORCE_PLATFORM:TYPE" + r.of + " is " + text::num(type) +
                    "; types 1 to 4 are read (types 5 to 7, 11, 12 and 21 are not)");
  r.type = static_cast<int>(type);
  if (r.type == 4) {
    const auto& m = plate_values(f, "CAL_MATRIX", 36, pp.count, field);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) r.calibration(i, j) = m[36 * k + 6 * j + i];
  }
  if (const C3dParameter* poly = f.parameter("FORCE_PLATFORM:FPCOPPOLY");
      r.type == 3 && poly && poly->numbers.size() >= 12 * (k + 1))
    r.cop_poly.assign(poly->numbers.begin() + static_cast<long>(12 * k),
                      poly->numbers.begin() + static_cast<long>(12 * k + 12));
  r.to_m = metres_per_unit(f.point_units, field);
  read_channels(f, pp, k, field, r);
  read_placement(pp, k, field, r);
  return r;
}

// One analog sample of a plate in its own axes: the force pressing on it (N) and the centre of
// pressure relative to its surface centre (m; zero while unloaded, where it is undefined).
struct PlateSample {
  Eigen::Vector3d force, cop;
};

// Type 3's centre-of-pressure correction (Kistler's polynomial, as ezc3d applies it), in the
// point units its coefficients are given in.
Eigen::Vector3d kistler_corrected(const PlateReader& r, Eigen::Vector3d cop) {
  if (r.cop_poly.empty()) return cop;
  const double x = cop.x() / r.to_m, y = cop.y() / r.to_m;
  const auto& p = r.cop_poly;
  const double dx = (p[0] * std::pow(y, 4) + p[1] * y * y + p[2]) * std::pow(x, 3) +
                    (p[3] * std::pow(y, 4) + p[4] * y * y + p[5]) * x;
  const double dy = (p[6] * std::pow(x, 4) + p[7] * x * x + p[8]) * std::pow(y, 3) +
                    (p[9] * std::pow(x, 4) + p[10] * x * x + p[11]) * y;
  return {(x - dx) * r.to_m, (y - dy) * r.to_m, 0};
}

// The plate's reading of its channels' values ch (r.channel's order, zero removed).
PlateSample sample_of(const PlateReader& r, const double (&ch)[8], double moment_to_nm) {
  PlateSample p;
  if (r.type == 1) {
    p.force = {ch[0], ch[1], ch[2]};
    p.cop = Eigen::Vector3d(ch[3], ch[4], 0) * r.cop_to_m;
    return p;
  }
  Eigen::Vector3d moment;
  if (r.type == 3) {
    const double a = r.origin.x(), b = r.origin.y();
    p.force = {ch[0] + ch[1], ch[2] + ch[3], ch[4] + ch[5] + ch[6] + ch[7]};
    moment = {b * (ch[4] + ch[5] - ch[6] - ch[7]), a * (ch[5] + ch[6] - ch[4] - ch[7]),
              b * (ch[1] - ch[0]) + a * (ch[2] - ch[3])};
    moment += p.force.cross(Eigen::Vector3d(0, 0, r.origin.z()));
  } else {
    Eigen::Matrix<double, 6, 1> raw;
    for (int i = 0; i < 6; ++i) raw[i] = ch[i];
    raw = r.calibration * raw;
    p.force = raw.head<3>();
    moment = raw.tail<3>() * moment_to_nm + p.force.cross(r.origin);
  }
  p.cop = std::abs(p.force.z()) > 1.0
              ? Eigen::Vector3d(-moment.y() / p.force.z(), moment.x() / p.force.z(), 0)
              : Eigen::Vector3d::Zero();
  if (r.type == 3 && std::abs(p.force.z()) > 1.0) p.cop = kistler_corrected(r, p.cop);
  return p;
}

PlateSample plate_sample(const C3dFile& f, const PlateReader& r, std::size_t s, double moment_to_nm,
                         const std::string& field) {
  const std::size_t channels = f.analog_labels.size();
  double ch[8] = {};
  for (std::size_t i = 0; i < r.channel.size(); ++i) {
    ch[i] = f.analogs[s * channels + r.channel[i]] - (r.zero.empty() ? 0.0 : r.zero[i]);
    if (!std::isfinite(ch[i]))
      fail(field, "analog channel " + std::to_string(r.channel[i] + 1) + " ('" +
                      f.analog_labels[r.channel[i]] + "')" + r.of + " is not a number at sample " +
                      std::to_string(s + 1));
  }
  return sample_of(r, ch, moment_to_nm);
}

constexpr double kCopCheckN = 100;  // a foot's load, well above the plates' noise
// How far past its edge a CoP may fall: a foot half off the plate, noise at a light load; far
// less than the metres that a moment read 1000 times too large puts it off.
constexpr double kCopOffPlateM = 0.25;

// How far the centre of pressure falls outside the plate's surface at its worst loaded sample
// (m), and that sample: 0 when it stays on the plate.
std::pair<double, std::size_t> worst_off_plate(const C3dFile& f, const PlateReader& r,
                                               double moment_to_nm, const std::string& field) {
  std::pair<double, std::size_t> worst{0, 0};
  const std::size_t samples = f.frames * f.analog_per_frame;
  for (std::size_t s = 0; s < samples; ++s) {
    const PlateSample p = plate_sample(f, r, s, moment_to_nm, field);
    if (std::abs(p.force.z()) < kCopCheckN) continue;
    const double off =
        std::max(std::abs(p.cop.x()) - r.half_size.x(), std::abs(p.cop.y()) - r.half_size.y());
    if (off > worst.first) worst = {off, s};
  }
  return worst;
}

// The moments' unit and the ORIGIN's sign, checked by where they put the centre of pressure: a
// plate whose moments are labelled N·m but hold N·mm (Vicon 370 and early Nexus files) puts it
// metres off the plate, where N·mm puts it on; that is read as N·mm, with a warning. An ORIGIN
// whose x and y give the vector from the surface's centre to the transducer rather than back
// (its z, 0, cannot say which: Vicon Nexus 2.1's two-belt treadmill in rtosim's walking_1.c3d)
// puts it off the plate where negated it lies under the foot; it is read negated, with a warning.
// A CoP off the plate every way is refused, naming the plate, the sample and the parameters
// that place it.
double checked_moment_unit(const C3dFile& f, PlateReader& r, const std::string& field,
                           std::vector<Warning>& warnings) {
  const auto [off, s] = worst_off_plate(f, r, r.moment_to_nm, field);
  if (off <= kCopOffPlateM) return r.moment_to_nm;
  const std::string where = r.name + "'s centre of pressure lies " + text::num(off) +
                            " m outside the plate at analog sample " + std::to_string(s + 1);
  if (r.type != 1 && r.type != 3 && r.moment_to_nm == 1 &&
      worst_off_plate(f, r, 1e-3, field).first <= kCopOffPlateM) {
    warnings.push_back({"plate_moment_units",
                        where + " with its moments in N·m as labelled ('" + r.moment_units +
                            "'); read as N·mm it stays on the plate, so they were read as N·mm",
                        field});
    return 1e-3;
  }
  if (r.type != 1 && r.type != 3 && r.origin.z() == 0 && r.origin.head<2>().norm() > 0) {
    PlateReader negated = r;
    negated.origin = -r.origin;
    if (worst_off_plate(f, negated, r.moment_to_nm, field).first <= kCopOffPlateM) {
      warnings.push_back(
          {"plate_origin_sign",
           where + " with FORCE_PLATFORM:ORIGIN (" + text::num(r.origin.x() / r.to_m) + ", " +
               text::num(r.origin.y() / r.to_m) +
               ", 0) as the vector from the transducer to the surface's centre, as the format "
               "has it; negated (the centre to the transducer, which a z of 0 cannot tell "
               "apart) it stays on the plate at every loaded sample, so it was read negated",
           field});
      r.origin = negated.origin;
      return r.moment_to_nm;
    }
  }
  fail(field, where + " (a load of more than " + text::num(kCopCheckN) +
                  " N): check FORCE_PLATFORM:CORNERS and ORIGIN" + r.of +
                  " and its moment channels' ANALOG:UNITS" +
                  (r.moment_units.empty() ? "" : " ('" + r.moment_units + "')"));
}

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
std::string newtons(double v) { return fixed(v, 1); }

// An offset removed: one that alone reads as a foot's contact (kPlateLoadedN). Under it the plate
// is left as read, so that a zeroed plate's reading does not change (the sample sets' zeroed plates
// read 0-7 N while unloaded: their noise and drift), but from kZeroOffsetKeptN on it is said.
constexpr double kZeroOffsetN = kPlateLoadedN, kZeroOffsetKeptN = 10;
constexpr std::size_t kMinUnloadedFrames = 5;

// A plate that reads a force while no foot is over it has its zero offset left in (the lab's
// software zeroes a plate on its unloaded frames; some exports do not): each channel's median
// over the frames in which the markers put no foot over the plate (FeetSpans) is taken as its
// zero and removed, with a warning saying how much and from which frames. A plate with fewer than
// kMinUnloadedFrames such frames keeps its offset (plate_grf refuses it if it then never unloads).
void remove_zero_offset(const C3dFile& f, PlateReader& r, const LabAxes& axes,
                        const FeetSpans& feet, const std::string& field,
                        std::vector<Warning>& warnings) {
  const Eigen::Vector3d fwd = axes.forward_sign * Eigen::Vector3d::Unit(axes.forward);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const double x =
          (r.centre + r.rotation * Eigen::Vector3d(sx * r.half_size.x(), sy * r.half_size.y(), 0))
              .dot(fwd);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  const std::vector<std::size_t> samples = unloaded_samples(f, feet, lo, hi);
  if (samples.size() < kMinUnloadedFrames * std::max<std::size_t>(f.analog_per_frame, 1)) return;
  std::vector<double> zero = channel_medians(f, r.channel, samples);
  if (r.type == 1) zero[3] = zero[4] = 0;  // its centre of pressure has no zero
  double ch[8] = {};
  std::copy(zero.begin(), zero.end(), ch);
  const Eigen::Vector3d offset = r.rotation * sample_of(r, ch, r.moment_to_nm).force;
  const std::string reads = r.name + " reads " + newtons(offset.norm()) +
                            " N (lab X, Y, Z: " + newtons(offset.x()) + ", " + newtons(offset.y()) +
                            ", " + newtons(offset.z()) + ") while no foot is over it";
  if (offset.norm() < kZeroOffsetN) {
    if (offset.norm() >= kZeroOffsetKeptN)
      warnings.push_back({"plate_zero_offset_kept",
                          reads +
                              " (the median over the frames the markers put both feet more "
                              "than " +
                              text::num(kFootMarginM) + " m from it in): left in, under the " +
                              text::num(kZeroOffsetN) +
                              " N a contact starts at; the foot on it carries that much more",
                          field});
    return;
  }
  r.zero = zero;
  const std::size_t frame0 = samples.front() / f.analog_per_frame,
                    frame1 = samples.back() / f.analog_per_frame;
  const double t0 = (static_cast<double>(f.first_frame - 1 + static_cast<long>(frame0))) /
                    f.point_rate_hz,
               t1 = (static_cast<double>(f.first_frame - 1 + static_cast<long>(frame1))) /
                    f.point_rate_hz;
  warnings.push_back(
      {"plate_zero_offset",
       reads + ": its zero offset, each channel's median over the " +
           std::to_string(samples.size() / f.analog_per_frame) + " frames between " + fixed(t0, 2) +
           " and " + fixed(t1, 2) +
           " s in which the markers put both feet (heel, ankle, forefoot) more than " +
           text::num(kFootMarginM) +
           " m from its forward edges, was removed from its channels, as labs' software zeroes "
           "a plate on its unloaded frames",
       field});
}

// The plate's force on the body and its CoP, projected on the sagittal axes, at every analog
// sample; a plate pulling down while loaded is reversed (plate_sign.hpp), with a warning.
PlateSeries plate_series(const C3dFile& f, PlateReader r, const LabAxes& axes,
                         const std::string& field, std::vector<Warning>& warnings) {
  if (!r.unit_note.empty())
    warnings.push_back({"plate_channel_units",
                        r.name + ": " + r.unit_note +
                            "; read as N and N times the point unit (the moments), as labs "
                            "that label calibrated channels so mean, and its centre of pressure "
                            "checked to lie on the plate",
                        field});
  const double moment_to_nm = checked_moment_unit(f, r, field, warnings);
  const Eigen::Vector3d fwd = axes.forward_sign * Eigen::Vector3d::Unit(axes.forward);
  const Eigen::Vector3d up = axes.up_sign * Eigen::Vector3d::Unit(axes.up);
  const std::size_t samples = f.frames * f.analog_per_frame;
  PlateSeries p{r.name, {}, {}, {}, {}};
  for (std::size_t s = 0; s < samples; ++s) {
    const PlateSample ps = plate_sample(f, r, s, moment_to_nm, field);
    if (ps.force.cwiseAbs().maxCoeff() > kMaxForceN)
      fail(field, "analog sample " + std::to_string(s + 1) + r.of + ": a force of " +
                      text::num(ps.force.cwiseAbs().maxCoeff()) +
                      " N (beyond 100 kN): check ANALOG:SCALE and ANALOG:OFFSET");
    const Eigen::Vector3d on_body = -(r.rotation * ps.force);
    const Eigen::Vector3d cop = r.rotation * ps.cop + r.centre;
    p.fx_n.push_back(on_body.dot(fwd));
    p.fy_n.push_back(on_body.dot(up));
    const bool far = cop.cwiseAbs().maxCoeff() > kMaxPositionM;
    p.cop_x_m.push_back(far ? r.centre.dot(fwd) : cop.dot(fwd));
    p.cop_y_m.push_back(far ? r.centre.dot(up) : cop.dot(up));
  }
  if (reverse_if_downward(p))
    warnings.push_back(
        {"plate_force_reversed",
         r.name + "'s channels give a downward force on the body while loaded: taken as the "
                  "ground's force already (the sign reversed); the centre of pressure does not "
                  "depend on it",
         field});
  return p;
}

// A plate the request maps to no foot and that cannot be read: kept unloaded under its name, so
// the mapping still names it, with a warning saying why it was not read.
PlateSeries unread_plate(std::size_t k, std::size_t samples, const RequestError& why,
                         const std::string& field, std::vector<Warning>& warnings) {
  const std::string name = "plate_" + std::to_string(k + 1);
  warnings.push_back({"plate_not_read",
                      name + " (mapped to none in grf.plate_to_foot) was not read: " + why.what(),
                      field});
  return {name, std::vector<double>(samples, 0.0), std::vector<double>(samples, 0.0),
          std::vector<double>(samples, 0.0), std::vector<double>(samples, 0.0)};
}

}  // namespace

double metres_per_unit(const std::string& units, const std::string& field) {
  if (units == "mm") return 1e-3;
  if (units == "cm") return 1e-2;
  // Some writers truncate "meters" to the parameter's 4 characters ("mete").
  if (units == "m" || units == "mete" || units == "meter" || units == "meters" || units == "metre")
    return 1.0;
  fail(field, "POINT:UNITS is '" + units + "'; mm, cm or m are read");
}

PlateGrfInput plates_from_c3d(const C3dFile& f, const LabAxes& axes, const std::string& field,
                              const std::set<std::string>& unused, const FeetSpans* feet) {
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
    g.time_s.push_back(static_cast<double>(f.first_frame - 1) / f.point_rate_hz +
                       static_cast<double>(s) / f.analog_rate_hz);
  std::vector<bool> used_channel(f.analog_labels.size(), false);
  for (std::size_t k = 0; k < pp.count; ++k) {
    try {
      PlateReader reader = plate_reader(f, pp, k, field);
      if (feet) remove_zero_offset(f, reader, axes, *feet, field, g.warnings);
      g.plates.push_back(plate_series(f, reader, axes, field, g.warnings));
      for (std::size_t c : reader.channel) used_channel[c] = true;
    } catch (const RequestError& e) {
      if (!unused.contains("plate_" + std::to_string(k + 1))) throw;
      g.plates.push_back(unread_plate(k, samples, e, field, g.warnings));
    }
  }
  for (std::size_t c = 0; c < used_channel.size(); ++c)
    if (!used_channel[c]) g.ignored_columns.push_back(f.analog_labels[c]);
  return g;
}

std::vector<PlateInLab> plates_in_lab(const C3dFile& f, const std::string& field) {
  const PlateParameters pp = plate_parameters(f, field);
  std::vector<PlateInLab> out;
  std::vector<Warning> unused;
  for (std::size_t k = 0; k < pp.count; ++k) {
    PlateInLab p{"plate_" + std::to_string(k + 1), "", {}, {}, {}};
    try {
      PlateReader r = plate_reader(f, pp, k, field);
      const double moment_to_nm = checked_moment_unit(f, r, field, unused);
      for (std::size_t s = 0; s < f.frames * f.analog_per_frame; ++s) {
        const PlateSample ps = plate_sample(f, r, s, moment_to_nm, field);
        const Eigen::Vector3d force = r.rotation * ps.force, cop = r.rotation * ps.cop + r.centre;
        p.force_n.push_back({force.x(), force.y(), force.z()});
        p.cop_m.push_back({cop.x(), cop.y(), cop.z()});
        p.normal_force_n.push_back(ps.force.z());
      }
    } catch (const RequestError& e) {
      p = {p.name, e.what(), {}, {}, {}};
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace og::api
