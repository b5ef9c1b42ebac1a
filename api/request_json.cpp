#include "request_json.hpp"

#include <cmath>
#include <functional>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <sstream>

#include "analysis/names.hpp"
#include "analysis/pipeline.hpp"
#include "core/anthropometry.hpp"
#include "core/model.hpp"
#include "core/moment_fit.hpp"
#include "formats/base64.hpp"
#include "formats/c3d_input.hpp"
#include "formats/c3d_subject.hpp"
#include "formats/registry.hpp"
#include "measurements_json.hpp"
#include "model_request.hpp"
#include "request_fields.hpp"

namespace og::api {
namespace {

using nlohmann::json;

void increasing(const std::vector<double>& v, const std::string& field) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      fail(field + "[" + std::to_string(i) + "]", "'" + field + "' must be strictly increasing");
}

// A height or mass the request leaves out, taken from the kinematics' file (a C3D trial's
// PROCESSING or SUBJECT group) where the lab entered it, with a warning naming the parameter.
std::optional<double> from_file(const json& j, const char* key, double lo, double hi,
                                std::optional<double> value, const std::string& parameter,
                                KinematicsInput* k) {
  const std::string field = std::string("subject.") + key;
  if (j.contains(key)) return number(j[key], field, lo, hi);
  if (!value) return std::nullopt;
  if (!(*value >= lo && *value <= hi))
    fail(field, quoted(field) + " is not given and the C3D file's " + parameter + " value " +
                    std::to_string(*value) + " is out of range: give it");
  k->warnings.push_back({"subject_from_file",
                         quoted(field) + " not given: " + std::to_string(*value) +
                             " from the C3D file (" + parameter + ", as the lab entered it)",
                         field});
  return value;
}

double subject_value(const json& j, const char* key, double lo, double hi,
                     std::optional<double> value, const std::string& parameter,
                     KinematicsInput* k) {
  if (const auto v = from_file(j, key, lo, hi, value, parameter, k)) return *v;
  const std::string field = std::string("subject.") + key;
  const bool mass = std::string(key) == "mass_kg";
  std::string looked;
  for (const char* p : mass ? std::span<const char* const>(kC3dMassParameters)
                            : std::span<const char* const>(kC3dHeightParameters))
    looked += (looked.empty() ? "" : ", ") + std::string(p);
  fail(field,
       quoted(field) + " is required" +
           (k ? ": the kinematics file gives none (a C3D trial's " + looked +
                    ": this file carries none of them); give it"
              : std::string()),
       "missing_field");
}

SubjectInput parse_subject(const json& j, KinematicsInput* k) {
  object_at(j, "subject");
  only_keys(j, "subject",
            {"height_m", "mass_kg", "segment_lengths_m", "age_years", "measurements_m"});
  SubjectInput s;
  const FileSubject file = k ? k->file_subject : FileSubject{};
  s.height_m = subject_value(j, "height_m", kHeightBoundsM.lo, kHeightBoundsM.hi, file.height_m,
                             file.height_from, k);
  s.mass_kg = subject_value(j, "mass_kg", kMassBoundsKg.lo, kMassBoundsKg.hi, file.mass_kg,
                            file.mass_from, k);
  if (!j.contains("mass_kg")) s.mass_from_file = file.mass_from;
  if (j.contains("segment_lengths_m")) {
    const json& l = object_at(j["segment_lengths_m"], "subject.segment_lengths_m");
    only_keys(l, "subject.segment_lengths_m", {"foot", "shank", "thigh", "hat"});
    const auto get = [&](const char* k, std::optional<double>& dst) {
      if (l.contains(k))
        dst = number(l[k], std::string("subject.segment_lengths_m.") + k, 0.05, 1.5);
    };
    get("foot", s.lengths.foot_m);
    get("shank", s.lengths.shank_m);
    get("thigh", s.lengths.thigh_m);
    get("hat", s.lengths.hat_m);
  }
  if (j.contains("age_years")) s.age_years = number(j["age_years"], "subject.age_years", 1, 120);
  return s;
}

int integer(const json& j, const std::string& field, double lo, double hi);

GaitEvents parse_events(const json& j) {
  const std::string path = "kinematics.events";
  object_at(j, path);
  only_keys(j, path,
            {"heel_strike_r_s", "toe_off_l_s", "heel_strike_l_s", "toe_off_r_s", "stride_time_s"});
  GaitEvents e;
  const auto get = [&](const char* k) {
    if (!j.contains(k))
      fail(join(path, k), quoted(join(path, k)) + " is required", "missing_field");
    return number(j[k], join(path, k), -1e6, 1e6);
  };
  e.heel_strike_r_s = get("heel_strike_r_s");
  e.toe_off_l_s = get("toe_off_l_s");
  e.heel_strike_l_s = get("heel_strike_l_s");
  e.toe_off_r_s = get("toe_off_r_s");
  // Optional (0: not given), so that a response's events can be sent back as they are.
  if (j.contains("stride_time_s"))
    e.stride_time_s = number(j["stride_time_s"], join(path, "stride_time_s"), 0.3, 5.0);
  return e;
}

void check_event_order(const GaitEvents& e) {
  if (!(e.toe_off_l_s > e.heel_strike_r_s && e.heel_strike_l_s > e.toe_off_l_s &&
        e.toe_off_r_s > e.heel_strike_l_s && e.toe_off_r_s < e.heel_strike_r_s + e.stride_time_s))
    fail("kinematics.events",
         "events must be in the order heel_strike_r < toe_off_l < heel_strike_l "
         "< toe_off_r, within the stride",
         "events_out_of_order");
}

// Series that are one stride: enough samples over a plausible stride time.
void check_one_stride(const KinematicsInput& k, const std::string& field) {
  if (k.time_s.size() < 20) fail(field, "at least 20 samples over the stride are needed");
  const double stride = k.time_s.back() - k.time_s.front();
  if (stride < 0.3 || stride > 5.0) fail(field, "the samples must span one stride of 0.3 to 5 s");
}

// Given events of series that are one stride: it starts at the right heel strike.
GaitEvents stride_events(GaitEvents e, const KinematicsInput& k) {
  const double t0 = k.time_s.front(), stride = k.time_s.back() - t0;
  const double half_sample = 0.5 * stride / static_cast<double>(k.time_s.size() - 1);
  if (std::abs(e.heel_strike_r_s - t0) > half_sample)
    fail("kinematics.events.heel_strike_r_s",
         "the kinematics must start at the right heel strike (first sample)");
  if (e.stride_time_s > 0 && std::abs(e.stride_time_s - stride) > half_sample)
    fail("kinematics.events.stride_time_s",
         "'kinematics.events.stride_time_s' must be the time the samples span (" +
             json(stride).dump() + " s)");
  e.stride_time_s = stride;
  check_event_order(e);
  return e;
}

// Given events in a recording name the stride to analyse: from heel_strike_r_s for stride_time_s.
// stride_time_s is required here: a recording may hold more strides than the one named, so its
// end says nothing about where the stride ends.
GaitEvents recording_events(GaitEvents e, const KinematicsInput& k) {
  const double first = k.time_s.front(), last = k.time_s.back();
  const std::string span = " (" + json(first).dump() + " to " + json(last).dump() + " s)";
  if (e.heel_strike_r_s < first || e.heel_strike_r_s >= last)
    fail("kinematics.events.heel_strike_r_s",
         "'kinematics.events.heel_strike_r_s' is outside the recording" + span +
             frames_left_out_note(k));
  if (e.stride_time_s == 0)
    fail("kinematics.events.stride_time_s",
         "'kinematics.events.stride_time_s' (to the next right heel strike) is required with "
         "events in a recording",
         "missing_field");
  if (e.heel_strike_r_s + e.stride_time_s > last + 1e-6)
    fail("kinematics.events.stride_time_s",
         "the stride ends after the recording" + span + frames_left_out_note(k));
  check_event_order(e);
  return e;
}

// The samples' times: time_s as given, or percent_gait_cycle of stride_time_s.
std::vector<double> parse_sample_times(const json& j) {
  std::vector<double> time_s;
  if (j.contains("time_s") == j.contains("percent_gait_cycle"))
    fail("kinematics.time_s",
         "give exactly one of 'kinematics.time_s' or 'kinematics.percent_gait_cycle'",
         "missing_field");
  if (j.contains("time_s")) {
    if (j.contains("stride_time_s"))
      fail("kinematics.stride_time_s",
           "'stride_time_s' goes with 'percent_gait_cycle', not 'time_s'");
    time_s = numbers(j["time_s"], "kinematics.time_s", -1e6, 1e6);
    increasing(time_s, "kinematics.time_s");
  } else {
    const auto pct = numbers(j["percent_gait_cycle"], "kinematics.percent_gait_cycle", 0, 100);
    increasing(pct, "kinematics.percent_gait_cycle");
    if (!j.contains("stride_time_s"))
      fail("kinematics.stride_time_s",
           "'kinematics.stride_time_s' is required with percent_gait_cycle", "missing_field");
    const double stride = number(j["stride_time_s"], "kinematics.stride_time_s", 0.3, 5.0);
    if (pct.empty() || pct.front() != 0 || pct.back() != 100)
      fail("kinematics.percent_gait_cycle",
           "'kinematics.percent_gait_cycle' must run from 0 to 100");
    for (double p : pct) time_s.push_back(p / 100 * stride);
  }
  return time_s;
}

// angles_deg: every series of the format (angle_names), one value per time sample.
void parse_angle_series(const json& j, const std::string& format, KinematicsInput& k) {
  if (!j.contains("angles_deg"))
    fail("kinematics.angles_deg", "'kinematics.angles_deg' is required", "missing_field");
  const json& a = object_at(j["angles_deg"], "kinematics.angles_deg");
  const std::vector<std::string>& names = angle_names(k.format);
  for (const auto& [key, value] : a.items())
    if (std::find(names.begin(), names.end(), key) == names.end())
      fail("kinematics.angles_deg." + key, "unknown angle '" + key + "' for format " + format,
           "unknown_field");
  for (const std::string& n : names) {
    const std::string field = "kinematics.angles_deg." + n;
    if (!a.contains(n)) fail(field, "'" + field + "' is required", "missing_field");
    auto v = numbers(a[n], field, -360, 360);
    if (v.size() != k.time_s.size())
      fail(field, "'" + field + "' has " + std::to_string(v.size()) + " samples, time has " +
                      std::to_string(k.time_s.size()));
    k.angles_deg[n] = std::move(v);
  }
}

// The right hip's path (with the trunk angle's markers) and, optionally, the left one's.
void parse_hip_paths(const json& j, KinematicsInput& k) {
  const std::pair<const char*, std::array<std::vector<double>*, 2>> paths[2] = {
      {"hip_position_m", {&k.hip_x_m, &k.hip_y_m}},
      {"left_hip_position_m", {&k.hip_l_x_m, &k.hip_l_y_m}}};
  for (const auto& [key, xy] : paths) {
    if (!j.contains(key)) continue;
    const std::string path = join("kinematics", key);
    const json& h = object_at(j[key], path);
    only_keys(h, path, {"x", "y"});
    for (int c = 0; c < 2; ++c) {
      const std::string field = join(path, c == 0 ? "x" : "y");
      if (!h.contains(c == 0 ? "x" : "y"))
        fail(field, quoted(field) + " is required", "missing_field");
      auto v = numbers(h[c == 0 ? "x" : "y"], field, -1e4, 1e4);
      if (v.size() != k.time_s.size())
        fail(field, quoted(field) + " must have one value per time sample");
      *xy[c] = std::move(v);
    }
  }
  if (!k.hip_l_x_m.empty() && k.hip_x_m.empty())
    fail("kinematics.hip_position_m",
         "'kinematics.left_hip_position_m' needs 'kinematics.hip_position_m' (the right hip)",
         "missing_field");
}

// marker_lengths_m: the thighs' and shanks' marker distances, one value per time sample.
void parse_marker_lengths(const json& j, KinematicsInput& k) {
  if (j.contains("marker_lengths_m")) {
    const std::string path = "kinematics.marker_lengths_m";
    const json& m = object_at(j["marker_lengths_m"], path);
    only_keys(m, path, {"thigh_r", "shank_r", "thigh_l", "shank_l"});
    for (const auto& [key, value] : m.items()) {
      const std::string field = join(path, key);
      auto v = numbers(value, field, kMinMarkerLengthM, kMaxMarkerLengthM);
      if (v.size() != k.time_s.size())
        fail(field, quoted(field) + " must have one value per time sample");
      k.marker_lengths_m[key] = std::move(v);
    }
  }
}

// The array forms: time_s or percent_gait_cycle, angles_deg, hip_position_m (one stride).
KinematicsInput parse_kinematics_arrays(const json& j, const std::string& format) {
  if (j.contains("text"))
    fail("kinematics.text", "'kinematics.text' goes with format " +
                                format_names([](const FileFormat& f) {
                                  return f.holds_kinematics() && f.content == FileContent::kText;
                                }) +
                                ", not " + format);
  KinematicsInput k;
  k.format = format == "segment_angles" ? AngleFormat::kSegmentAngles : AngleFormat::kJointAngles;
  k.time_s = parse_sample_times(j);
  check_one_stride(k, "kinematics.time_s");
  parse_angle_series(j, format, k);
  parse_hip_paths(j, k);
  parse_marker_lengths(j, k);
  return k;
}

// A file's series come from the file: the array forms' keys are refused with it.
void no_array_keys(const json& j, const std::string& format, const std::string& file_field) {
  for (const char* key : {"time_s", "percent_gait_cycle", "angles_deg", "hip_position_m",
                          "left_hip_position_m", "marker_lengths_m"})
    if (j.contains(key))
      fail(join("kinematics", key), quoted(join("kinematics", key)) +
                                        " goes with the array formats; with format " + format +
                                        " the file in " + quoted(file_field) + " holds the series");
}

// A text file's content, in "kinematics.text".
std::string kinematics_text(const json& j, const std::string& format) {
  if (j.contains("data_base64"))
    fail("kinematics.data_base64",
         "'kinematics.data_base64' goes with format " + format_names([](const FileFormat& f) {
           return f.holds_kinematics() && f.content == FileContent::kBinary;
         }) + " (a binary file); a " +
             format + " file is text, in 'kinematics.text'");
  if (!j.contains("text"))
    fail("kinematics.text",
         "'kinematics.text' (the file's content) is required with format " + format,
         "missing_field");
  return text(j["text"], "kinematics.text");
}

// A binary file's bytes: given beside the body (the command line's files), or in
// "kinematics.data_base64".
std::string kinematics_bytes(const json& j, const FileFormat& f, const RequestFiles& files) {
  const std::string format = f.name;
  const std::string field = "kinematics.data_base64";
  for (const char* key : {"text", "stride_time_s"})
    if (j.contains(key))
      fail(join("kinematics", key), quoted(join("kinematics", key)) + " does not go with format " +
                                        format + ": the binary file is in " + quoted(field) +
                                        " and carries its own frame rate");
  if (files.kinematics_bytes) {
    if (j.contains("data_base64"))
      fail(field, quoted(field) + " is given twice: in the request and beside it");
    return *files.kinematics_bytes;
  }
  if (!j.contains("data_base64"))
    fail(field,
         quoted(field) + " (the " + upper_case_name(f) + " file, base64) is required with format " +
             format,
         "missing_field");
  return decode_base64(text(j["data_base64"], field), field);
}

// The options a format's reader takes: stride_time_s (a percent_gait_cycle column) and the
// OpenSim model family.
KinematicsReadOptions read_options(const json& j, const FileFormat& f, const std::string& field,
                                   const SubjectMeasurements& measurements) {
  KinematicsReadOptions o;
  o.field = field;
  o.measurements = measurements;
  if (j.contains("stride_time_s") && f.takes_stride_time)
    o.stride_time_s = number(j["stride_time_s"], "kinematics.stride_time_s", 0.3, 5.0);
  else if (j.contains("stride_time_s"))
    fail("kinematics.stride_time_s",
         std::string("'kinematics.stride_time_s' goes with a percent_gait_cycle column, not a .") +
             f.name + " file");
  if (j.contains("convention")) {
    o.convention = parse_convention(text(j["convention"], "kinematics.convention"));
    if (!o.convention)
      fail("kinematics.convention", "'kinematics.convention' must be gait2392 or rajagopal");
  }
  return o;
}

// A file of the registry's (formats/registry): text in "kinematics.text", or a binary one.
KinematicsInput parse_kinematics_file(const json& j, const FileFormat& f, const RequestFiles& files,
                                      std::optional<C3dTrial>& c3d,
                                      const SubjectMeasurements& measurements) {
  const bool binary = f.content == FileContent::kBinary;
  const std::string field = binary ? "kinematics.data_base64" : "kinematics.text";
  no_array_keys(j, f.name, field);
  const std::string content = binary ? kinematics_bytes(j, f, files) : kinematics_text(j, f.name);
  KinematicsFile file = read_kinematics(f, content, read_options(j, f, field, measurements));
  if (!file.kinematics.recording) check_one_stride(file.kinematics, field);
  c3d = std::move(file.c3d);
  return std::move(file.kinematics);
}

// Which foot's heel strike starts the stride cut from a recording (with stride_index: the
// index-th of that foot's complete strides).
Side parse_stride_side(const json& j, const KinematicsInput& k) {
  const std::string field = "kinematics.stride_side";
  if (!k.recording)
    fail(field,
         "'kinematics.stride_side' picks a stride of a recording (csv with time_s, mot, trc or "
         "c3d); these series are one stride, from a right heel strike");
  if (j.contains("events"))
    fail(field,
         "give 'kinematics.events' or 'kinematics.stride_side', not both: given events name a "
         "right stride");
  const std::string side = text(j["stride_side"], field);
  if (side != "right" && side != "left")
    fail(field, "'kinematics.stride_side' must be right or left, not '" + side + "'");
  return side == "right" ? Side::kRight : Side::kLeft;
}

KinematicsInput parse_kinematics(const json& j, const RequestFiles& files,
                                 std::optional<C3dTrial>& c3d,
                                 const SubjectMeasurements& measurements) {
  const std::string path = "kinematics";
  object_at(j, path);
  only_keys(j, path,
            {"format", "time_s", "percent_gait_cycle", "stride_time_s", "angles_deg",
             "hip_position_m", "left_hip_position_m", "marker_lengths_m", "events", "text",
             "data_base64", "stride_index", "stride_side", "convention"});
  const std::string format =
      j.contains("format") ? text(j["format"], "kinematics.format") : "segment_angles";
  const FileFormat* file_format = find_format(format);
  KinematicsInput k;
  if (j.contains("convention") && !(file_format && file_format->takes_convention))
    fail("kinematics.convention",
         "'kinematics.convention' (an OpenSim model family) goes with format " +
             or_list(format_name_list([](const FileFormat& f) { return f.takes_convention; })));
  if (format == "segment_angles" || format == "joint_angles") {
    k = parse_kinematics_arrays(j, format);
  } else if (file_format && file_format->holds_kinematics()) {
    k = parse_kinematics_file(j, *file_format, files, c3d, measurements);
  } else {
    fail("kinematics.format",
         "'kinematics.format' must be segment_angles, joint_angles, " +
             format_names([](const FileFormat& f) { return f.holds_kinematics(); }));
  }
  if (j.contains("stride_index")) {
    if (!k.recording)
      fail("kinematics.stride_index",
           "'kinematics.stride_index' picks a stride of a recording (csv with time_s, mot, trc "
           "or c3d); "
           "these series are one stride");
    if (j.contains("events"))
      fail("kinematics.stride_index",
           "give 'kinematics.events' or 'kinematics.stride_index', not both: given events name "
           "the stride");
    k.stride_index = integer(j["stride_index"], "kinematics.stride_index", 0, 100000);
  }
  if (j.contains("stride_side")) k.stride_side = parse_stride_side(j, k);
  // Without events they are detected in the pipeline (core/gait_events).
  if (j.contains("events")) {
    const GaitEvents e = parse_events(j["events"]);
    k.events = k.recording ? recording_events(e, k) : stride_events(e, k);
  }
  return k;
}

GrfInput parse_grf_side(const json& j, const std::string& path) {
  object_at(j, path);
  only_keys(j, path,
            {"percent_gait_cycle", "fx_n", "fy_n", "cop_rel_ankle_x_m", "cop_rel_ankle_y_m"});
  GrfInput g;
  const auto get = [&](const char* k, double lo, double hi, bool nulls) {
    if (!j.contains(k))
      fail(join(path, k), quoted(join(path, k)) + " is required", "missing_field");
    return numbers(j[k], join(path, k), lo, hi, nulls);
  };
  g.percent_gait_cycle = get("percent_gait_cycle", 0, 100, false);
  increasing(g.percent_gait_cycle, join(path, "percent_gait_cycle"));
  g.fx_n = get("fx_n", -5000, 5000, true);
  g.fy_n = get("fy_n", -500, 10000, true);
  g.cop_rel_ankle_x_m = get("cop_rel_ankle_x_m", -1, 1, true);
  g.cop_rel_ankle_y_m = get("cop_rel_ankle_y_m", -1, 1, true);
  for (const auto* v : {&g.fx_n, &g.fy_n, &g.cop_rel_ankle_x_m, &g.cop_rel_ankle_y_m})
    if (v->size() != g.percent_gait_cycle.size())
      fail(path, "every series of '" + path + "' must have as many samples as percent_gait_cycle");
  return g;
}

// grf.plate_to_foot: which plate is whose (none: not used).
std::map<std::string, std::optional<Side>> parse_plate_to_foot(const json& g) {
  std::map<std::string, std::optional<Side>> out;
  if (!g.contains("plate_to_foot")) return out;
  const json& m = object_at(g["plate_to_foot"], "grf.plate_to_foot");
  for (const auto& [plate, foot] : m.items()) {
    const std::string field = join("grf.plate_to_foot", plate);
    const std::string f = text(foot, field);
    if (f != "right" && f != "left" && f != "none")
      fail(field, quoted(field) + " must be right, left or none");
    out[plate] = f == "none"    ? std::nullopt
                 : f == "right" ? std::optional<Side>(Side::kRight)
                                : std::optional<Side>(Side::kLeft);
  }
  return out;
}

// The plates of the kinematics' own file (a C3D trial), which holds markers and plates on one
// clock (formats/c3d_input).
PlateGrfInput plates_of_kinematics_file(const json& g, const FileFormat& f,
                                        const std::optional<C3dTrial>& c3d) {
  const std::string format = f.name;
  if (g.contains("data_base64") || g.contains("text"))
    fail(g.contains("text") ? "grf.text" : "grf.data_base64",
         "with grf.format " + format + " the force plates are read from the kinematics' " +
             upper_case_name(f) +
             " file ('kinematics.data_base64'), which holds markers and plates on one clock");
  only_keys(g, "grf", {"format", "plate_to_foot"});
  if (!c3d)
    fail("grf.format", "grf.format " + format + " takes the force plates of the kinematics' " +
                           upper_case_name(f) + " file: give kinematics.format " + format +
                           " with kinematics.data_base64");
  std::set<std::string> unused;  // only the plates mapped to a foot need to be readable
  for (const auto& [plate, foot] : parse_plate_to_foot(g))
    if (!foot) unused.insert(plate);
  return plates_from_c3d(c3d->file, c3d->axes, "kinematics.data_base64", unused, &c3d->feet);
}

// The plates of a lab frame turned 180 deg about up, as the kinematics' (a marker file walked
// towards -X): forward positions and forces change sign, vertical ones do not.
void turn_about_up(PlateGrfInput& plates) {
  for (PlateSeries& p : plates.plates)
    for (auto* v : {&p.fx_n, &p.cop_x_m})
      for (double& x : *v) x = -x;
}

// The force-plate files' formats, then those whose plates are the kinematics file's own: "mot,
// sto or c3d".
std::string grf_format_names() {
  auto names = format_name_list([](const FileFormat& f) { return f.read_grf != nullptr; });
  for (const auto& n : format_name_list([](const FileFormat& f) { return f.grf_from_kinematics; }))
    names.push_back(n);
  return or_list(names);
}

// A force-plate file of the registry's (formats/registry): a text file in grf.text (OpenSim
// external loads), or the plates of the kinematics' C3D file; and optionally which plate is whose.
PlateGrfInput parse_grf_file(const json& g, const std::optional<C3dTrial>& c3d) {
  const std::string format = text(g["format"], "grf.format");
  const FileFormat* f = find_format(format);
  PlateGrfInput p;
  if (f && f->grf_from_kinematics) {
    p = plates_of_kinematics_file(g, *f, c3d);
  } else {
    only_keys(g, "grf", {"format", "text", "plate_to_foot"});
    if (!f || !f->read_grf)
      fail("grf.format", "'grf.format' must be " + grf_format_names() +
                             " (or leave it out and give grf.right/left)");
    if (!g.contains("text"))
      fail("grf.text", "'grf.text' (the file's content) is required with grf.format",
           "missing_field");
    p = f->read_grf(text(g["text"], "grf.text"));
  }
  p.plate_to_foot = parse_plate_to_foot(g);
  return p;
}

int integer(const json& j, const std::string& field, double lo, double hi) {
  const double v = number(j, field, lo, hi);
  if (v != std::floor(v)) fail(field, "'" + field + "' must be a whole number");
  return static_cast<int>(v);
}

template <class E>
E choice(const json& j, const std::string& field,
         const std::function<std::optional<E>(const std::string&)>& parse, const char* allowed) {
  const auto v = parse(text(j, field));
  if (!v) fail(field, "'" + field + "' must be one of " + allowed);
  return *v;
}

// ga's search: CMA-ES over windows of knots where this build has pagmo (asked for, or ga's
// default); without pagmo, cmaes asked for is refused, and ga's default falls back to the
// per-sample ESCH search, which the response says (docs/fit_windows.md).
void ga_search(bool algorithm_given, FitOptions& f) {
  const bool cmaes = f.global == GlobalAlgorithm::kCmaes;
  if (cmaes && f.method != FitMethod::kGa)
    fail("options.fit.ga_algorithm", "'options.fit.ga_algorithm' cmaes goes with method ga");
  if (f.method != FitMethod::kGa || (algorithm_given && !cmaes)) return;
  if (cmaes_available()) {
    f = with_window_cmaes(f);
  } else if (cmaes) {
    fail("options.fit.ga_algorithm",
         "'options.fit.ga_algorithm' cmaes: " + cmaes_unavailable_reason() +
             ", choose esch, crs2_lm or isres");
  } else {
    f.cmaes_fallback = true;
  }
}

FitOptions parse_fit(const json& j) {
  const std::string path = "options.fit";
  object_at(j, path);
  only_keys(j, path,
            {"method", "seed", "max_evaluations", "population", "step_s", "effort_weight",
             "ga_algorithm", "local_algorithm"});
  FitOptions f;
  const auto at = [&](const char* k) { return join(path, k); };
  if (j.contains("method"))
    f.method =
        choice<FitMethod>(j["method"], at("method"), parse_fit_method, "none, local, ga, hybrid");
  if (j.contains("seed"))
    f.seed = static_cast<unsigned>(integer(j["seed"], at("seed"), 0, 2147483647));
  if (j.contains("max_evaluations"))
    f.max_evaluations = integer(j["max_evaluations"], at("max_evaluations"), 100, 5e6);
  if (j.contains("population")) f.population = integer(j["population"], at("population"), 0, 10000);
  if (j.contains("step_s")) f.step_s = number(j["step_s"], at("step_s"), 0.0005, 0.01);
  if (j.contains("effort_weight"))
    f.effort_weight = number(j["effort_weight"], at("effort_weight"), 0, 1);
  if (j.contains("ga_algorithm"))
    f.global = choice<GlobalAlgorithm>(j["ga_algorithm"], at("ga_algorithm"), parse_global,
                                       "cmaes, crs2_lm, esch, isres");
  ga_search(j.contains("ga_algorithm"), f);
  if (j.contains("local_algorithm"))
    f.local = choice<LocalAlgorithm>(j["local_algorithm"], at("local_algorithm"), parse_local,
                                     "bobyqa, slsqp, gauss_newton");
  return f;
}

void parse_stiffness(const json& j, AnalysisOptions& o) {
  const std::string path = "options.stiffness";
  object_at(j, path);
  only_keys(j, path,
            {"joint", "k_min_nm_per_rad", "k_max_nm_per_rad", "points", "side", "rest_angle_deg",
             "engagement", "refit", "refit_points"});
  StiffnessOptions& s = o.stiffness;
  PassiveElement& e = s.element;
  const auto at = [&](const char* k) { return join(path, k); };
  if (j.contains("joint"))
    e.joint = choice<JointKind>(j["joint"], at("joint"), parse_element_joint, "ankle, knee, hip");
  if (j.contains("k_min_nm_per_rad"))
    s.k_min_nm_per_rad = number(j["k_min_nm_per_rad"], at("k_min_nm_per_rad"), 0, 1e5);
  if (j.contains("k_max_nm_per_rad"))
    s.k_max_nm_per_rad = number(j["k_max_nm_per_rad"], at("k_max_nm_per_rad"), 0, 1e5);
  if (s.k_max_nm_per_rad && !(*s.k_max_nm_per_rad > s.k_min_nm_per_rad.value_or(0.0)))
    fail(at("k_max_nm_per_rad"), quoted(at("k_max_nm_per_rad")) + " must exceed k_min_nm_per_rad");
  if (j.contains("points")) s.points = integer(j["points"], at("points"), 2, 10001);
  if (j.contains("side"))
    e.side = choice<ElementSide>(j["side"], at("side"), parse_element_side, "both, left, right");
  if (j.contains("engagement")) {
    const JointKind joint = e.joint;
    e.engagement = choice<Engagement>(
        j["engagement"], at("engagement"),
        [joint](const std::string& v) { return parse_engagement(v, joint); },
        joint == JointKind::kAnkle ? "bilateral, dorsiflexion, plantarflexion"
                                   : "bilateral, flexion, extension (at the knee and hip)");
  }
  if (j.contains("rest_angle_deg")) {
    const json& r = j["rest_angle_deg"];
    if (r.is_string()) {
      if (r.get<std::string>() != "optimize")
        fail(at("rest_angle_deg"),
             quoted(at("rest_angle_deg")) + " must be a number or \"optimize\"");
      s.optimise_rest_angle = true;
    } else {
      e.rest_rad = rad(number(r, at("rest_angle_deg"), -45, 45));
    }
  }
  const bool refit = j.contains("refit") && [&] {
    if (!j["refit"].is_boolean())
      fail(at("refit"), quoted(at("refit")) + " must be true or false", "invalid_type");
    return j["refit"].get<bool>();
  }();
  if (j.contains("refit_points") && !refit)
    fail(at("refit_points"), quoted(at("refit_points")) + " goes with refit: true");
  o.refit_points =
      refit
          ? (j.contains("refit_points") ? integer(j["refit_points"], at("refit_points"), 2, 21) : 5)
          : 0;
}

// A population the global optimiser cannot start from on the request's model is refused here, not
// met as a failed fit halfway through the analysis.
void require_usable_population(const AnalysisRequest& r) {
  const FitOptions& fit = r.options.fit;
  const bool global = fit.method == FitMethod::kGa || fit.method == FitMethod::kHybrid;
  if (!global || fit.population == 0) return;
  const Model model = make_model(
      scale_body(r.subject.height_m, r.subject.mass_kg, r.subject.lengths), r.options.model);
  const int minimum = minimum_population(model, fit.global);
  if (fit.population < minimum)
    fail("options.fit.population",
         "'options.fit.population' must be 0 (the algorithm's default) "
         "or at least " +
             std::to_string(minimum) + " for " + global_name(fit.global) + " on this model");
}

// A two-way option by its names (analysis/names): true for the first.
bool two_way(const json& j, const std::string& field, const TwoWayOption& names) {
  const std::string c = text(j, field);
  if (c != names.on && c != names.off)
    fail(field, quoted(field) + " must be " + names.on + " or " + names.off);
  return c == names.on;
}

// options.plate_filter_cutoff_hz: "none" or 0 (the plates raw), or a cutoff in Hz. Above 100 Hz
// a low-pass is no longer one a gait lab applies to its plates (and on a contact's grid of at
// most 400 samples, 1.5-2 ms apart, no longer below its Nyquist frequency).
double plate_filter_cutoff(const json& j) {
  constexpr const char* kField = "options.plate_filter_cutoff_hz";
  const std::string must =
      "'options.plate_filter_cutoff_hz' must be \"none\" or 0 (the plates' "
      "forces raw, as Plug-in Gait and OpenSim take them), or a cutoff from "
      "1 to 100 Hz";
  if (j.is_string()) {
    if (j.get<std::string>() != "none") fail(kField, must);
    return 0;
  }
  if (!j.is_number()) fail(kField, must, "invalid_type");
  const double v = j.get<double>();
  if (v == 0) return 0;
  if (!(v >= 1 && v <= 100)) fail(kField, must);
  return v;
}

// options.processing: auto (the default: the lab's processing for a C3D that carries its Plug-in
// Gait moments with its plates, else ours; analysis/processing_choice.hpp) or a processing by
// name. plug_in_gait sets both cut-offs, so asking for either as well would leave unclear which
// one ran, and that is refused by its field; under auto a cut-off given means ours with it.
void apply_processing(const json& j, AnalysisOptions& o) {
  constexpr const char* kField = "options.processing";
  const std::optional<Processing> p = parse_processing(text(j["processing"], kField));
  if (!p)
    fail(kField,
         "'options.processing' must be auto (the default: plug_in_gait for a C3D trial that "
         "carries the lab's Plug-in Gait moments and is sent with its force plates, default "
         "otherwise), default (ours: the plates filtered with the kinematics) or plug_in_gait "
         "(Vicon Nexus's Plug-in Gait: the markers as the file has them, filtered at " +
             std::to_string(static_cast<int>(kPlugInGaitKinematicsCutoffHz)) +
             " Hz, the plates raw)");
  o.processing = *p;
  if (*p != Processing::kPlugInGait) return;
  for (const char* cutoff : {"filter_cutoff_hz", "plate_filter_cutoff_hz"})
    if (j.contains(cutoff))
      fail(std::string("options.") + cutoff,
           "'options." + std::string(cutoff) +
               "' cannot be given with 'options.processing' plug_in_gait, which sets it; "
               "leave one of them out");
}

AnalysisOptions parse_options(const json& j) {
  object_at(j, "options");
  only_keys(j, "options",
            {"model", "filter_cutoff_hz", "plate_filter_cutoff_hz", "processing", "double_support",
             "hat_com_calibration", "residual_reduction", "segment_lengths", "samples", "fit",
             "stiffness"});
  AnalysisOptions o;
  if (j.contains("model")) {
    const auto p = parse_preset(text(j["model"], "options.model"));
    if (!p) fail("options.model", "'options.model' must be paper6 or foot7");
    o.model = *p;
  }
  if (j.contains("filter_cutoff_hz"))
    o.filter_cutoff_hz = number(j["filter_cutoff_hz"], "options.filter_cutoff_hz", 1, 30);
  if (j.contains("plate_filter_cutoff_hz"))
    o.plate_filter_cutoff_hz = plate_filter_cutoff(j["plate_filter_cutoff_hz"]);
  o.cutoff_given = j.contains("filter_cutoff_hz") || j.contains("plate_filter_cutoff_hz");
  if (j.contains("processing")) apply_processing(j, o);
  if (j.contains("double_support")) {
    const auto s = parse_split(text(j["double_support"], "options.double_support"));
    if (!s)
      fail("options.double_support",
           "'options.double_support' must be min_effort, smooth_transition, foot_contact or "
           "linear_handover");
    o.double_support = *s;
  }
  if (j.contains("hat_com_calibration"))
    o.calibrate_hat_com =
        two_way(j["hat_com_calibration"], "options.hat_com_calibration", kHatComCalibration);
  if (j.contains("residual_reduction"))
    o.cop_prior =
        two_way(j["residual_reduction"], "options.residual_reduction", kResidualReduction);
  if (j.contains("segment_lengths")) {
    // rigid: the name before `height`, kept so that no request breaks.
    const std::string c = text(j["segment_lengths"], "options.segment_lengths");
    if (c != "recording" && c != "markers" && c != "height" && c != "rigid")
      fail("options.segment_lengths",
           "'options.segment_lengths' must be recording, markers or height (rigid: height)");
    o.segment_lengths = c == "recording" ? SegmentLengthMode::kRecording
                        : c == "markers" ? SegmentLengthMode::kMarkers
                                         : SegmentLengthMode::kHeight;
    o.follow_marker_lengths = o.segment_lengths != SegmentLengthMode::kHeight;
  }
  if (j.contains("samples")) o.samples = integer(j["samples"], "options.samples", 11, 1001);
  if (j.contains("fit")) o.fit = parse_fit(j["fit"]);
  if (j.contains("stiffness")) parse_stiffness(j["stiffness"], o);
  return o;
}

}  // namespace

AnalysisRequest parse_request(const json& body, const RequestFiles& files) {
  object_at(body, "");
  only_keys(body, "", {"subject", "kinematics", "grf", "options", "model", "static"});
  AnalysisRequest r;
  std::optional<C3dTrial> c3d;  // a C3D kinematics file, whose plates grf.format c3d takes
  if (body.contains("subject")) object_at(body["subject"], "subject");
  // What a marker trial's joint centres take: the reader needs them.
  const SubjectMeasurements measurements =
      parse_measurements(body.contains("subject") ? body["subject"] : json::object());
  if (body.contains("kinematics"))
    r.kinematics = parse_kinematics(body["kinematics"], files, c3d, measurements);
  // With kinematics, the file may give the height and mass; parse_subject names what is missing.
  if (!body.contains("subject") && !r.kinematics)
    fail("subject", "'subject' is required", "missing_field");
  r.subject = parse_subject(body.contains("subject") ? body["subject"] : json::object(),
                            r.kinematics ? &*r.kinematics : nullptr);
  if (body.contains("grf")) {
    const json& g = object_at(body["grf"], "grf");
    if (g.contains("format")) {
      r.grf_plates = parse_grf_file(g, c3d);
      if (!r.kinematics)
        fail("grf.format",
             "a force-plate file needs the kinematics recorded with it ('kinematics'): the plates' "
             "centres of pressure are in the lab frame and their times on the lab's clock");
      if (r.kinematics->markers_off_opensim_frame)
        fail("grf.format",
             "the .trc's markers are not in OpenSim's frame (up +Y): its hip lies above its heels "
             "and its toes ahead of them along " +
                 r.kinematics->lab_axes +
                 ", while a force-plate file's plates are read with up +Y and forward +X: write "
                 "both files in one Y-up frame (OpenSim's), or send the trial as a C3D with its "
                 "plates");
      if (r.kinematics->turned_about_up) turn_about_up(*r.grf_plates);
    } else {
      only_keys(g, "grf", {"right", "left"});
      if (g.contains("right")) r.grf[0] = parse_grf_side(g["right"], "grf.right");
      if (g.contains("left")) r.grf[1] = parse_grf_side(g["left"], "grf.left");
    }
  }
  if (body.contains("options")) r.options = parse_options(body["options"]);
  // The model's lengths go with its posed angles (both in `recording` mode only).
  const bool model_lengths = r.options.segment_lengths == SegmentLengthMode::kRecording;
  if (body.contains("model"))
    r.lab_model =
        parse_lab_model(body["model"], r.kinematics && model_lengths ? &*r.kinematics : nullptr);
  if (body.contains("static"))
    r.static_trial = parse_static_trial(body["static"], r.kinematics, measurements);
  // A lab's scaled model gives the HAT's centre of mass: the calibration, which stands in for an
  // unknown one, is then off unless asked for (docs/subject_model.md has what it cost).
  const bool calibration_asked = body.contains("options") && body["options"].is_object() &&
                                 body["options"].contains("hat_com_calibration");
  if (r.lab_model && r.options.segment_lengths == SegmentLengthMode::kRecording &&
      !calibration_asked)
    r.options.calibrate_hat_com = false;
  require_usable_population(r);
  return r;
}

}  // namespace og::api
