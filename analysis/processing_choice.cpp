#include "processing_choice.hpp"

#include <cstdio>
#include <set>

#include "names.hpp"

namespace og::api {
namespace {

// The kinematics' frame rate (Hz), 0 where it cannot be told.
double frame_rate_hz(const KinematicsInput& k) {
  const std::vector<double>& t = k.time_s;
  if (t.size() < 2 || !(t.back() > t.front())) return 0;
  return (t.size() - 1) / (t.back() - t.front());
}

// The file's points that hold the lab's joint moments, in name order ("LAnkleMoment, LHipMoment,
// ..."; the same for a stride solved mirrored), empty where it has none.
std::string lab_moment_points(const KinematicsInput& k) {
  if (!k.lab) return "";
  std::set<std::string> names;
  for (const auto& [key, point] : k.lab->points)
    if (key.starts_with("moment.")) names.insert(point);
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string hz(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g Hz", v);
  return b;
}

// Why auto chose the lab's processing, naming the file's points.
std::string lab_outputs_with_plates(const std::string& points) {
  return "the C3D carries the lab's model moments (" + points +
         ") and the request sends its force plates";
}

ProcessingChoice chosen(Processing ran, const char* decided_by, std::string reason) {
  return {Processing::kAuto, ran, decided_by, std::move(reason)};
}

// auto's rules, in order (choose_processing).
ProcessingChoice auto_choice(const AnalysisRequest& req) {
  const AnalysisOptions& o = req.options;
  const std::string ours = "OrthoGait's own processing (default: kinematics and plates at " +
                           hz(o.filter_cutoff_hz) + ")";
  if (o.cutoff_given || o.filter_cutoff_hz != kDefaultFilterCutoffHz || o.plate_filter_cutoff_hz)
    return chosen(Processing::kDefault, "cutoff_given",
                  "options.filter_cutoff_hz or options.plate_filter_cutoff_hz was given: " + ours +
                      " with those cut-offs");
  const std::string points = req.kinematics ? lab_moment_points(*req.kinematics) : "";
  if (points.empty())
    return chosen(Processing::kDefault, "no_lab_outputs",
                  "the kinematics carry no lab's model moments (a C3D's Plug-in Gait *Moment "
                  "points): " +
                      ours);
  if (!req.grf_plates)
    return chosen(Processing::kDefault, "no_plates",
                  "the C3D carries the lab's moments (" + points +
                      ") but the request sends no force plates (grf): the kinematics-only moments' "
                      "uncertainty is calibrated at " +
                      ours);
  const double rate = frame_rate_hz(*req.kinematics);
  if (rate <= 2 * kPlugInGaitKinematicsCutoffHz) {
    char b[40];
    std::snprintf(b, sizeof b, "%.3g Hz", rate);
    return chosen(Processing::kDefault, "frame_rate",
                  "the C3D carries the lab's moments (" + points + "), but at its " + b +
                      " frames the lab's " + hz(kPlugInGaitKinematicsCutoffHz) +
                      " filters nothing: " + ours);
  }
  return chosen(Processing::kPlugInGait, "lab_outputs_with_plates",
                lab_outputs_with_plates(points) +
                    ": the lab's own processing "
                    "(plug_in_gait: the markers at " +
                    hz(kPlugInGaitKinematicsCutoffHz) +
                    ", the plates raw) ran, to compare with reference.lab; options.processing "
                    "default asks for OrthoGait's own (both at " +
                    hz(kDefaultFilterCutoffHz) + ")");
}

}  // namespace

ProcessingChoice choose_processing(const AnalysisRequest& req) {
  const Processing asked = req.options.processing;
  if (asked != Processing::kAuto)
    return {asked, asked, "request",
            "options.processing " + processing_name(asked) + " was asked for"};
  return auto_choice(req);
}

ProcessingChoice no_plate_met_a_stance(const ProcessingChoice& c) {
  return {c.requested, Processing::kDefault, "no_plate_under_a_foot",
          "the C3D carries the lab's moments, but none of its plates met a stance of the stride, "
          "so nothing is solved bottom-up: OrthoGait's own processing (default), at which the "
          "kinematics-only moments' uncertainty is calibrated"};
}

AnalysisRequest with_processing(AnalysisRequest req, const ProcessingChoice& c) {
  AnalysisOptions& o = req.options;
  o.processing = c.ran;
  o.processing_choice = c;
  if (c.ran == Processing::kPlugInGait) {
    o.filter_cutoff_hz = kPlugInGaitKinematicsCutoffHz;
    o.plate_filter_cutoff_hz = 0;
  }
  return req;
}

std::vector<Warning> processing_warnings(const AnalysisRequest& req) {
  std::vector<Warning> out;
  if (req.options.processing != Processing::kPlugInGait) return out;
  const bool from_file = req.options.processing_choice.requested == Processing::kAuto;
  out.push_back(
      {"processing_reproduces_lab",
       std::string(from_file
                       ? "options.processing auto (its default) chose plug_in_gait, since " +
                             lab_outputs_with_plates(lab_moment_points(*req.kinematics)) + ". It"
                       : "options.processing plug_in_gait") +
           " reproduces Vicon Nexus's Plug-in Gait processing (the markers as the file has them, "
           "filtered only at " +
           hz(kPlugInGaitKinematicsCutoffHz) +
           ", the plates raw at the frames) to compare with that lab's own moments: these are the "
           "lab's numbers, not the subject's moments with the physically matched cut-offs of the "
           "default (" +
           (from_file ? "options.processing default" : "leave the option out") +
           " for those). Only the legs solved from a plate are processed so: a leg's samples off a "
           "plate (a swing leg, or a foot loaded from the kinematics' total force, which the lab "
           "does not compute) are OrthoGait's own processing's. With unequal cut-offs the first "
           "50-100 ms of each stance carry an impact artefact (Bisseling & Hof 2006), largest at "
           "the hip",
       "options.processing"});
  if (!req.kinematics) return out;
  const double rate = frame_rate_hz(*req.kinematics);
  if (rate == 0 || rate > 2 * kPlugInGaitKinematicsCutoffHz) return out;
  char b[200];
  std::snprintf(b, sizeof b,
                "the kinematics' frames are %.3g Hz, so the plug_in_gait preset's %g Hz is at or "
                "above their Nyquist frequency (%.3g Hz) and filters nothing",
                rate, kPlugInGaitKinematicsCutoffHz, rate / 2);
  out.push_back({"processing_unfiltered_at_frame_rate",
                 std::string(b) +
                     ": the markers' own noise reaches the moments unless the lab's software "
                     "filtered them before export, as Nexus does",
                 "options.processing"});
  return out;
}

}  // namespace og::api
