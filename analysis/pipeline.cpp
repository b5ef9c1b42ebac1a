#include "pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/foot_positions.hpp"
#include "core/gait_events.hpp"
#include "core/gait_kinematics.hpp"
#include "core/landing.hpp"
#include "core/model.hpp"
#include "default_gait.hpp"
#include "fit_agreement.hpp"
#include "grf_plausibility.hpp"
#include "hip_centres.hpp"
#include "lab_reference.hpp"
#include "legs_off_plates.hpp"
#include "mass_from_plates.hpp"
#include "measured_feet.hpp"
#include "mirrored_sides.hpp"
#include "moment_uncertainty.hpp"
#include "plate_grf.hpp"
#include "processing_choice.hpp"
#include "report.hpp"
#include "sampled_series.hpp"
#include "subject_model.hpp"
#include "walk_criteria.hpp"

namespace og::api {
namespace {

std::vector<double> series(const KinematicsInput& k, const std::string& name) {
  const auto it = k.angles_deg.find(name);
  std::vector<double> out = it->second;
  for (double& v : out) v = rad(v);
  return out;
}

// The request's kinematics as SI segment angles on the recording's own clock (validated already:
// every series present, time increasing). The analysis sees only these from here on.
SegmentAngles segment_angles(const KinematicsInput& k) {
  SegmentAngles a;
  a.hip_x_m = k.hip_x_m;
  a.hip_y_m = k.hip_y_m;
  a.hip_l_x_m = k.hip_l_x_m;
  a.hip_l_y_m = k.hip_l_y_m;
  for (int s = 0; s < kSegmentCount; ++s)
    if (const auto it = k.marker_lengths_m.find(kSegmentNames[s]); it != k.marker_lengths_m.end())
      a.marker_length_m[s] = it->second;
  a.time_s = k.time_s;
  if (k.format == AngleFormat::kSegmentAngles) {
    for (int s = 0; s < kSegmentCount; ++s) a.angle_rad[s] = series(k, kSegmentNames[s]);
    return a;
  }
  // Joint angles (docs/model.md §1): hip flexion = thigh - trunk, knee flexion = thigh - shank,
  // ankle dorsiflexion = foot - shank.
  a.angle_rad[kTrunk] = series(k, "trunk");
  for (const char* side : {"r", "l"}) {
    const bool r = side[0] == 'r';
    const auto hip = series(k, std::string("hip_") + side);
    const auto knee = series(k, std::string("knee_") + side);
    const auto ankle = series(k, std::string("ankle_") + side);
    auto& thigh = a.angle_rad[r ? kThighR : kThighL];
    auto& shank = a.angle_rad[r ? kShankR : kShankL];
    auto& foot = a.angle_rad[r ? kFootR : kFootL];
    for (std::size_t i = 0; i < hip.size(); ++i) {
      thigh.push_back(a.angle_rad[kTrunk][i] + hip[i]);
      shank.push_back(thigh.back() - knee[i]);
      foot.push_back(shank.back() + ankle[i]);
    }
  }
  return a;
}

// The series from t0 to t1: the samples strictly between, and both ends interpolated (event
// times are rarely sample times).
SegmentAngles cut(const SegmentAngles& a, double t0, double t1) {
  SegmentAngles out;
  out.time_s.push_back(t0);
  for (double t : a.time_s)
    if (t > t0 + 1e-9 && t < t1 - 1e-9) out.time_s.push_back(t);
  out.time_s.push_back(t1);
  const auto at = [&](const std::vector<double>& x) {
    std::vector<double> v;
    if (x.empty()) return v;
    for (double t : out.time_s) v.push_back(interpolate(a.time_s, x, t));
    return v;
  };
  for (int s = 0; s < kSegmentCount; ++s) {
    out.angle_rad[s] = at(a.angle_rad[s]);
    out.marker_length_m[s] = at(a.marker_length_m[s]);
  }
  out.hip_x_m = at(a.hip_x_m), out.hip_y_m = at(a.hip_y_m);
  out.hip_l_x_m = at(a.hip_l_x_m), out.hip_l_y_m = at(a.hip_l_y_m);
  return out;
}

// The same series on a clock that starts at their first sample.
SegmentAngles from_zero(SegmentAngles a) {
  const double t0 = a.time_s.front();
  for (double& t : a.time_s) t -= t0;
  return a;
}

// The file's events within the kinematics' frames, on a clock starting at their first frame.
BothFeetEvents file_events_from_zero(const FileEvents& e, const std::vector<double>& time_s) {
  BothFeetEvents out;
  const double t0 = time_s.front(), t1 = time_s.back();
  for (int k = 0; k < 2; ++k) {
    for (double t : e.heel_strike_s[k])
      if (t >= t0 && t <= t1) out[k].heel_strike_s.push_back(t - t0);
    for (double t : e.toe_off_s[k])
      if (t >= t0 && t <= t1) out[k].toe_off_s.push_back(t - t0);
  }
  return out;
}

// How far the file's events may lie from those the kinematics give before a warning: a share of
// the stride, since detection from angles has its own error of a few frames.
constexpr double kEventsAgreeWithinStrideShare = 0.10;

// Each of the stride's file events against the nearest detected one of its foot and kind.
std::vector<Warning> check_file_events(const Stride& s, const BothFeetEvents& detected,
                                       double t_first) {
  const double limit = kEventsAgreeWithinStrideShare * (s.next_heel_strike_r_s - s.heel_strike_r_s);
  const struct {
    const char* name;
    double t;
    const std::vector<double>& found;
  } events[] = {{"right heel strike", s.heel_strike_r_s, detected[0].heel_strike_s},
                {"left toe-off", s.toe_off_l_s, detected[1].toe_off_s},
                {"left heel strike", s.heel_strike_l_s, detected[1].heel_strike_s},
                {"right toe-off", s.toe_off_r_s, detected[0].toe_off_s},
                {"next right heel strike", s.next_heel_strike_r_s, detected[0].heel_strike_s}};
  std::string off;
  for (const auto& e : events) {
    double nearest = std::numeric_limits<double>::infinity();
    for (double t : e.found)
      if (std::abs(t - e.t) < std::abs(nearest)) nearest = t - e.t;
    if (std::abs(nearest) > limit)
      off += std::string(off.empty() ? "" : "; ") + e.name + " at " +
             std::to_string(e.t + t_first) + " s: " +
             (std::isfinite(nearest) ? std::to_string(nearest) + " s to the kinematics' own"
                                     : std::string("none in the kinematics"));
  }
  if (off.empty()) return {};
  return {{"file_events_disagree",
           "the file's events (EVENT group, used for the stride) disagree with those the "
           "kinematics give by more than 10 % of the stride: " +
               off + "; check the events, or leave them to detection with 'kinematics.events'",
           "kinematics.data_base64"}};
}

// The events with the feet swapped: a left stride's, as complete_strides reads a right one's.
BothFeetEvents feet_swapped(const BothFeetEvents& ev) { return {ev[1], ev[0]}; }

// Why the detected or file events hold no stride to analyse, and what to do.
std::string no_stride_message(const KinematicsInput& k, const BothFeetEvents& ev) {
  return std::string(k.file_events ? "the file's events (EVENT group): " : "") + "no complete " +
         (k.stride_side ? "right " : "") +
         "stride in the recording (a right heel strike, then a left toe-off, a left heel strike "
         "and a right toe-off, then the next right heel strike" +
         (k.stride_side ? "" : "; or the same from a left heel strike") + "); " +
         (k.file_events ? "there are " : "detected ") + std::to_string(ev[0].heel_strike_s.size()) +
         " right and " + std::to_string(ev[1].heel_strike_s.size()) +
         " left heel strikes. Give 'kinematics.events' to name the stride; a file of one stride "
         "can use a percent_gait_cycle column" +
         flight_phase_note(ev, k.time_s.front()) + events_set_aside_note(k) +
         frames_left_out_note(k);
}

// A recording's heel strikes and toe-offs on a clock from its first frame: the file's events where
// it has them, else the detected ones; and the detected ones, which the file's are checked against.
struct RecordingEvents {
  BothFeetEvents used, detected;
};
RecordingEvents recording_events(const KinematicsInput& k, const SegmentAngles& recorded,
                                 const Body& body) {
  BothFeetEvents detected = detect_gait_events(from_zero(recorded), body);
  return {k.file_events ? file_events_from_zero(*k.file_events, k.time_s) : detected,
          std::move(detected)};
}

// One stride of the request's kinematics (from a right heel strike to the next), its events
// relative to that heel strike, and where they came from.
struct ChosenStride {
  SegmentAngles angles;  // its clock starts at the stride's heel strike
  // The stride with up to kAroundStrideS of its recording each side, on the stride's clock (empty
  // for a file of one stride).
  SegmentAngles around;
  GaitEvents events;
  StrideOrigin origin;
};

// A file of one stride, by definition from right heel strike to right heel strike: its events
// given, or detected within it.
void one_stride(const KinematicsInput& k, const SegmentAngles& recorded, const Body& body,
                ChosenStride& c) {
  const double t0 = k.time_s.front();
  c.angles = from_zero(recorded);
  c.origin.start_s = t0;
  if (k.events) {
    const GaitEvents& e = *k.events;  // the first sample is its heel strike (api/request_json)
    c.events = {0.0, e.toe_off_l_s - t0, e.heel_strike_l_s - t0, e.toe_off_r_s - t0,
                k.time_s.back() - t0};
    return;
  }
  const auto e = detect_cycle_events(c.angles, body);
  if (!e)
    throw RequestError("events_not_detected", "kinematics",
                       "the left toe-off, left heel strike and right toe-off could not be "
                       "detected in order within the stride; give 'kinematics.events'",
                       ErrorKind::kUnprocessable);
  c.events = *e;
}

// A recording's stride on its own clock: the given events', or the stride_index-th complete
// stride of the file's events or of the detected ones (those checked against the detected).
Stride recorded_stride(const KinematicsInput& k, const SegmentAngles& recorded, const Body& body,
                       StrideOrigin& origin) {
  Stride s;
  if (k.events) {
    const GaitEvents& e = *k.events;
    return {e.heel_strike_r_s, e.toe_off_l_s, e.heel_strike_l_s, e.toe_off_r_s,
            e.heel_strike_r_s + e.stride_time_s};
  }
  {
    const double t_first = k.time_s.front();  // detection's clock starts at 0
    const auto [ev, detected] = recording_events(k, recorded, body);
    const auto strides = complete_strides(ev);
    const int index = k.stride_index.value_or(0);
    if (strides.empty())
      throw RequestError("no_complete_stride", "kinematics", no_stride_message(k, ev),
                         ErrorKind::kUnprocessable);
    if (index >= static_cast<int>(strides.size()))
      throw RequestError("no_complete_stride", "kinematics.stride_index",
                         "'kinematics.stride_index' is " + std::to_string(index) +
                             " but the recording has " + std::to_string(strides.size()) +
                             " complete strides (the first is 0)",
                         ErrorKind::kUnprocessable);
    s = strides[index];
    if (k.file_events) origin.warnings = check_file_events(s, detected, t_first);
    for (double* t : {&s.heel_strike_r_s, &s.toe_off_l_s, &s.heel_strike_l_s, &s.toe_off_r_s,
                      &s.next_heel_strike_r_s})
      *t += t_first;
    origin.index = index;
    origin.complete_strides = static_cast<int>(strides.size());
  }
  return s;
}

// How much of a recording each side of its stride the plug_in_gait preset low-passes with it, as
// Nexus filters the whole trial: the 30 Hz filter's response has died out well within it.
constexpr double kAroundStrideS = 0.5;

// Given events are used as they are; otherwise they are detected (core/gait_events) with the
// subject's own leg geometry. A recording is cut to the chosen stride.
ChosenStride choose_stride(const KinematicsInput& k, const Body& body) {
  const SegmentAngles recorded = segment_angles(k);
  ChosenStride c;
  c.origin.events = k.events        ? EventsSource::kGiven
                    : k.file_events ? EventsSource::kFile
                                    : EventsSource::kDetected;
  c.origin.ignored_columns = k.ignored_columns;
  c.origin.convention_used = k.convention_used;
  c.origin.convention_decided_by = k.convention_decided_by;
  c.origin.convention_evidence = k.convention_evidence;
  c.origin.lab_axes = k.lab_axes;
  if (!k.recording) {
    one_stride(k, recorded, body, c);
    return c;
  }
  const Stride s = recorded_stride(k, recorded, body, c.origin);
  c.angles = from_zero(
      cut(recorded, s.heel_strike_r_s, std::min(s.next_heel_strike_r_s, k.time_s.back())));
  const double t_first = k.time_s.front(), t_last = k.time_s.back();
  c.around = cut(recorded, std::max(s.heel_strike_r_s - kAroundStrideS, t_first),
                 std::min(s.next_heel_strike_r_s + kAroundStrideS, t_last));
  for (double& t : c.around.time_s) t -= s.heel_strike_r_s;
  c.events = cycle_events(s);
  c.events.stride_time_s = c.angles.time_s.back();
  c.origin.start_s = s.heel_strike_r_s;
  if (c.angles.time_s.size() < 20)
    throw RequestError("too_few_samples", "kinematics",
                       "the stride has " + std::to_string(c.angles.time_s.size()) +
                           " samples; at least 20 are needed",
                       ErrorKind::kUnprocessable);
  if (c.events.stride_time_s < 0.3 || c.events.stride_time_s > 5.0)
    throw RequestError("invalid_events", "kinematics",
                       "the stride lasts " + std::to_string(c.events.stride_time_s) +
                           " s; a stride takes 0.3 to 5 s",
                       ErrorKind::kUnprocessable);
  return c;
}

// A gait the model cannot follow (wild angles, a subject far from the anthropometry) must not
// come back as NaN in a 200: refuse it as unanalysable instead.
void require_finite(const AnalysisResult& r) {
  const auto bad = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
  };
  bool any = bad(r.stiffness.j_nm_s) || !std::isfinite(r.stiffness.k_opt_nm_per_rad) ||
             !std::isfinite(r.stiffness.j_min_nm_s);
  for (const auto& m : r.moments_nm) any = any || bad(m);
  for (const auto* f : {&r.grf_right, &r.grf_left, &r.grf_total})
    any = any || bad(f->fx_n) || bad(f->fy_n);
  if (r.fit)
    for (const auto& s : r.fit->samples)
      for (double m : s.moment_nm) any = any || !std::isfinite(m);
  if (any)
    throw RequestError("analysis_not_finite", "kinematics",
                       "this gait could not be analysed: the model produced non-finite values",
                       ErrorKind::kUnprocessable);
}

// Winter's published ankle angle minus the model's foot - shank at time t of the default gait
// (wrapped into the cycle).
double published_minus_model_ankle(const KinematicSource& source, double stride_s, double t,
                                   Side side) {
  const DefaultGait& dg = default_gait();
  const double cycle_t = t - stride_s * std::floor(t / stride_s);
  const KinematicSample ks = source(cycle_t);
  const JointAngleSegments seg = joint_angle_segments(JointKind::kAnkle, side);
  return interpolate(dg.angles.time_s, dg.published_ankle_rad[static_cast<int>(side)],
                     winter_time_s(t, stride_s)) -
         (ks.q[seg.plus] - ks.q[seg.minus]);
}

// The paper's way at a few K: refit the moments with the spring inside the forward simulation.
// study_samples carry the study's angle zero; on the default gait the simulation's spring deflects
// with the model's joint angle shifted to that zero frame by frame.
void run_refits(const AnalysisRequest& req, const FitOptions& base, const RunControl& control,
                const Model& model, const KinematicSource& source,
                const std::vector<InverseDynamicsSample>& id,
                const std::vector<InverseDynamicsSample>& study_samples, AnalysisResult& r) {
  if (req.options.refit_points <= 0) return;
  const StiffnessStudy& st = r.stiffness;
  const double k_lo = st.k_nm_per_rad.front(), k_hi = st.k_nm_per_rad.back();
  std::vector<double> refit_k_nm_per_rad;
  for (int i = 0; i < req.options.refit_points; ++i)
    refit_k_nm_per_rad.push_back(k_lo +
                                 (k_hi - k_lo) * i / std::max(1, req.options.refit_points - 1));
  refit_k_nm_per_rad.push_back(st.k_opt_nm_per_rad);
  std::sort(refit_k_nm_per_rad.begin(), refit_k_nm_per_rad.end());
  PassiveElement element = req.options.stiffness.element;
  element.rest_rad = st.rest_angle_rad;
  for (double k : refit_k_nm_per_rad) {
    element.k_nm_per_rad = k;
    FitOptions fo = base;
    if (fo.method == FitMethod::kNone) fo.method = FitMethod::kLocal;
    fo.element = element;
    fo.support = &id;  // the analysis's support and split, as the fast path keeps them
    if (r.default_gait && element.joint == JointKind::kAnkle)
      fo.element_zero_shift = [&](double t, Side side) {
        return published_minus_model_ankle(source, r.events.stride_time_s, t, side);
      };
    const FitResult fr = fit_moments(model, r.events, source, r.time_s, fo, control);
    std::vector<std::array<double, kJointCount>> active;
    for (const auto& s : fr.samples) active.push_back(s.moment_nm);
    const auto per_joint = effort_per_joint(r.time_s, active);
    double refit_j = 0;
    for (double v : per_joint) refit_j += v;
    r.refit.push_back({k, effort_integral(study_samples, element), refit_j, per_joint});
  }
}

// The samples with the angles the orthosis study measures from: on the default gait, Winter's
// published ankle angle frame by frame (the zero his data and a goniometer use); else the
// request's own.
std::vector<InverseDynamicsSample> in_study_angles(const std::vector<InverseDynamicsSample>& id,
                                                   bool on_default_gait, double stride_s) {
  std::vector<InverseDynamicsSample> out = id;
  if (!on_default_gait) return out;
  const DefaultGait& dg = default_gait();
  for (auto& s : out)
    for (Side side : {Side::kRight, Side::kLeft})
      s.joint_angle_rad[joint_index(JointKind::kAnkle, side)] =
          interpolate(dg.angles.time_s, dg.published_ankle_rad[static_cast<int>(side)],
                      winter_time_s(s.time_s, stride_s));
  return out;
}

// One foot's stance from the cycle's samples (the left one wraps around the cycle's end).
StanceQuasiStiffness ankle_quasi_stiffness(const std::vector<InverseDynamicsSample>& s,
                                           const GaitEvents& e, Side side) {
  const double start = side == Side::kRight ? 0.0 : e.heel_strike_l_s;
  const double end = side == Side::kRight ? e.toe_off_r_s : e.toe_off_l_s + e.stride_time_s;
  const int ankle = joint_index(JointKind::kAnkle, side);
  std::vector<double> t, angle, moment;
  for (int lap = 0; lap < 2; ++lap)
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const double time = s[i].time_s + lap * e.stride_time_s;
      if (time < start || time > end) continue;
      t.push_back(time);
      angle.push_back(s[i].joint_angle_rad[ankle]);
      moment.push_back(s[i].moment_nm[ankle]);
    }
  return stance_quasi_stiffness(t, angle, moment);
}

// The stiffness study, how sure its K is, and the ankle's own quasi-stiffness.
void study_orthosis(const AnalysisRequest& req, const std::vector<InverseDynamicsSample>& samples,
                    AnalysisResult& r) {
  const StiffnessOptions& so = req.options.stiffness;
  r.stiffness_options = so;
  r.stiffness = stiffness_study(samples, so);
  const MomentProvenance provenance{r.model,
                                    r.events,
                                    r.time_s,
                                    r.bottom_up,
                                    r.foot_never_flat,
                                    r.corpus_coverage.no_hip_path,
                                    r.corpus_coverage.outside_range,
                                    r.cop_off_foot_ankle_error_nm_per_kg};
  r.moment_uncertainty_nm_per_kg = moment_uncertainty_nm_per_kg(provenance);
  for (int kind = 0; kind < 3; ++kind) {  // RMS over each leg's stance
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < r.time_s.size(); ++i)
      for (Side side : {Side::kRight, Side::kLeft})
        if (leg_phase(r.events, side, r.time_s[i]) != LegPhase::kSwing) {
          const double u = r.moment_uncertainty_nm_per_kg[i][3 * static_cast<int>(side) + kind];
          sum += u * u;
          ++count;
        }
    r.stance_uncertainty_nm_per_kg[kind] = count ? std::sqrt(sum / count) : 0.0;
  }
  r.k_interval_from_moments =
      k_star_spread(samples, so, r.stiffness.rest_angle_rad,
                    moment_error_patterns_nm(provenance, req.subject.mass_kg));
  r.verdict = identifiability(r.stiffness, r.k_interval_from_moments);
  for (Side side : {Side::kRight, Side::kLeft})
    r.quasi_stiffness[static_cast<int>(side)] = ankle_quasi_stiffness(samples, r.events, side);
}

}  // namespace

namespace {

// The stride's segment angles (the request's, or the default gait scaled to the subject), with
// its events and where it came from in r. The angles to low-pass: the stride's own, periodic; with
// the plug_in_gait preset the stride within its recording where the recording has frames beyond
// it (the wrap then at the window's ends, as Nexus filters the whole trial).
SegmentAngles stride_angles(const AnalysisRequest& req, const std::optional<KinematicsInput>& k,
                            const Body& table_body, AnalysisResult& r) {
  SegmentAngles angles, around;
  if (k) {
    ChosenStride stride = choose_stride(*k, table_body);
    angles = std::move(stride.angles);
    around = std::move(stride.around);
    r.events = stride.events;
    r.stride = stride.origin;
  } else {
    DefaultStride stride = default_stride_for(req.subject.height_m);
    angles = std::move(stride.angles);
    r.events = stride.events;
  }
  if (req.options.segment_lengths == SegmentLengthMode::kHeight)
    for (auto* a : {&angles, &around})
      for (auto& len : a->marker_length_m) len.clear();
  r.segments_follow_markers = std::ranges::any_of(
      angles.marker_length_m, [](const std::vector<double>& len) { return !len.empty(); });
  const std::string bad_events = check_events(r.events);
  if (!bad_events.empty())
    throw RequestError("invalid_events", "kinematics.events", bad_events,
                       ErrorKind::kUnprocessable);
  r.walk = walk_figures(angles, table_body);
  if (r.walk) require_walk(*r.walk, r.stride.start_s);
  const bool beyond = !around.time_s.empty() &&
                      (around.time_s.front() < 0 || around.time_s.back() > angles.time_s.back());
  if (req.options.processing == Processing::kPlugInGait && beyond) return around;
  return angles;
}

// The request's kinematics with an OpenSim pelvis's hip joint centres placed (hip_centres.hpp):
// from the lab's .osim when given, else from the file's model family's generic offset.
std::optional<KinematicsInput> with_hip_centres(const AnalysisRequest& req, AnalysisResult& r) {
  if (!req.kinematics || !req.kinematics->pelvis) return req.kinematics;
  KinematicsInput k = *req.kinematics;
  r.hip_centres = req.lab_model ? osim_hip_offset(*req.lab_model)
                                : family_hip_offset(k.convention_used, req.subject.height_m);
  place_hip_centres(k, *r.hip_centres);
  return k;
}

// The model (its HAT calibrated on the kinematics where asked) and the kinematics it is driven by
// (with the CoP-prior correction where asked and no force plate says otherwise).
struct ModelledGait {
  Body body;
  Model model;
  GaitKinematics kin;
};

// A foot's plate in double support says how the load passes between the feet, which the
// correction's handover prior (a linear handover between the feet's priors) only guesses: there
// the correction is carried over, linearly, from the samples beside that stretch, as the
// correction does without a handover prior (CopPriorOptions::handover_share_sd).
HatCorrection carried_over_where_measured(HatCorrection c, const MeasuredFeet& feet,
                                          const GaitEvents& events) {
  if (!feet.any() || c.time_s.empty()) return c;
  const auto ph = phases(events);
  const double T = events.stride_time_s;
  std::vector<bool> replaced(c.time_s.size());
  for (std::size_t i = 0; i < c.time_s.size(); ++i) {
    const MeasuredGrf m = feet.at(c.time_s[i]);
    replaced[i] = phase_at(ph, c.time_s[i]).kind == PhaseKind::kDoubleSupport && (m[0] || m[1]);
  }
  std::vector<double> t, ax;  // the samples kept, to interpolate from (periodic)
  for (std::size_t i = 0; i < c.time_s.size(); ++i)
    if (!replaced[i]) t.push_back(c.time_s[i]), ax.push_back(c.ax_m_s2[i]);
  if (t.empty()) return c;
  std::vector<double> tw = {t.back() - T}, aw = {ax.back()};
  tw.insert(tw.end(), t.begin(), t.end()), aw.insert(aw.end(), ax.begin(), ax.end());
  tw.push_back(t.front() + T), aw.push_back(ax.front());
  double acc2 = 0;
  for (std::size_t i = 0; i < c.time_s.size(); ++i) {
    if (replaced[i]) c.ax_m_s2[i] = interpolate(tw, aw, c.time_s[i]);
    acc2 += c.ax_m_s2[i] * c.ax_m_s2[i];
  }
  c.rms_m_s2 = std::sqrt(acc2 / c.time_s.size());
  return c;
}

ModelledGait modelled_gait(const AnalysisRequest& req, const Body& table_body,
                           const GaitKinematics& measured_kin, const MeasuredFeet& feet,
                           AnalysisResult& r) {
  if (req.options.calibrate_hat_com)
    r.hat_com = calibrate_hat_com(table_body, req.options.model, measured_kin, r.time_s);
  const Body body = with_hat_com_offset(table_body, r.hat_com ? r.hat_com->offset_x_m : 0.0);
  Model model = make_model(body, req.options.model);
  // Force plates measure what the prior would guess: with one under each foot, the kinematics
  // stay as measured; a foot without one keeps its prior, whatever the other foot stands on.
  const bool every_foot_measured = feet.foot[0] && feet.foot[1];
  if (req.options.cop_prior && !every_foot_measured)
    r.hat_correction = carried_over_where_measured(
        estimate_hat_correction(model, measured_kin, r.time_s), feet, r.events);
  return {body, std::move(model),
          r.hat_correction ? measured_kin.with_hat_correction(r.hat_correction->time_s,
                                                              r.hat_correction->ax_m_s2)
                           : measured_kin};
}

// The measured feet, once: the request's arrays, or what its force-plate file's plates became
// (with the file's and the plates' warnings, and the plates' assignments in r).
struct Measured {
  MeasuredFeet feet;
  std::vector<Warning> warnings;
};

// A lab's own plate filtering asked for (options.plate_filter_cutoff_hz): the moments near each
// heel strike then carry the impact artefact of unequal cut-offs, said so that nobody takes them
// for the subject's.
Warning unequal_cutoffs_warning(double plate_hz, double kinematics_hz) {
  char b[64];
  std::snprintf(b, sizeof b, "%g Hz", kinematics_hz);
  const std::string kin = b;
  std::snprintf(b, sizeof b, "filtered at %g Hz", plate_hz);
  const std::string plates =
      plate_hz > 0 ? b : "taken raw (each channel at the kinematics' frames)";
  return {"plates_filtered_unlike_kinematics",
          "the force plates were " + plates + ", the kinematics filtered at " + kin +
              " (options.plate_filter_cutoff_hz): with unequal cut-offs the joint moments in the "
              "first 50-100 ms of each stance carry an impact artefact (Bisseling & Hof 2006), the "
              "measured force's fast rise against segment accelerations that were filtered out, "
              "largest at the hip. This reproduces a lab that processes so; leave the option out "
              "(the plates filtered with the kinematics) for the subject's own moments",
          "options.plate_filter_cutoff_hz"};
}

// auto chose the lab's processing for the plates, and none of them met a stance (analyze then
// runs the default): thrown before the fit, the one costly step.
struct NoPlateMetAStance {};

Measured measured_feet(const AnalysisRequest& req, const GaitKinematics& kin,
                       const Body& table_body, AnalysisResult& r) {
  if (!req.grf_plates) {
    Measured out{feet_from_arrays(req.grf, r.events.stride_time_s), {}};
    if (req.options.plate_filter_cutoff_hz)
      out.warnings.push_back(
          {"plate_filter_unused",
           "options.plate_filter_cutoff_hz applies to a force-plate file (grf.format); " +
               std::string(out.feet.any() ? "the per-foot arrays are taken as given, unfiltered"
                                          : "the request has no force plates"),
           "options.plate_filter_cutoff_hz"});
    return out;
  }
  const PlateFilter filter{
      req.options.plate_filter_cutoff_hz.value_or(req.options.filter_cutoff_hz),
      req.kinematics->time_s};
  FeetFromPlates plates =
      grf_from_plates(*req.grf_plates, kin, table_body, r.stride.start_s, filter);
  r.plate_filter_cutoff_hz = filter.cutoff_hz;
  Measured out{std::move(plates.feet), req.grf_plates->warnings};
  // A named processing says so itself (processing_warning), naming the option that was asked for.
  if (filter.cutoff_hz != req.options.filter_cutoff_hz &&
      req.options.processing == Processing::kDefault)
    out.warnings.push_back(unequal_cutoffs_warning(filter.cutoff_hz, req.options.filter_cutoff_hz));
  out.warnings.insert(out.warnings.end(), plates.warnings.begin(), plates.warnings.end());
  r.plates = std::move(plates.contacts);
  if (!out.feet.any() && req.options.processing_choice.requested == Processing::kAuto &&
      req.options.processing == Processing::kPlugInGait)
    throw NoPlateMetAStance{};
  if (const auto w = pelvis_origin_warning(*req.kinematics, r.hip_centres))
    out.warnings.push_back(*w);
  return out;
}

// The angles at the output samples, and where the exports place each foot's CoP in the lab.
void record_kinematics(const std::vector<KinematicSample>& samples, const Body& table_body,
                       AnalysisResult& r) {
  for (const KinematicSample& ks : samples) {
    for (int s = 0; s < kSegmentCount; ++s) r.reference_angle_rad[s].push_back(ks.q[s]);
    if (ks.has_hip)
      for (Side side : {Side::kRight, Side::kLeft}) {
        const FootPositions f = foot_positions(table_body, ks, side);
        r.ankle_position_m[static_cast<int>(side)].push_back(f.ankle_m);
        r.sole_y_m[static_cast<int>(side)].push_back(std::min(f.heel_m.y(), f.toe_m.y()));
      }
  }
}

void record_inverse_dynamics(const std::vector<InverseDynamicsSample>& id, AnalysisResult& r) {
  const auto push = [](ForceSeries& f, const Vec2& v, double cop) {
    f.fx_n.push_back(v.x());
    f.fy_n.push_back(v.y());
    f.cop_rel_ankle_x_m.push_back(cop);
  };
  for (const auto& s : id) {
    for (int j = 0; j < kJointCount; ++j) r.moments_nm[j].push_back(s.moment_nm[j]);
    for (int side = 0; side < 2; ++side) r.bottom_up[side].push_back(s.bottom_up[side]);
    const bool on_plate = s.root_loads.root_measured;
    r.root_residual_fx_n.push_back(on_plate ? s.root_loads.residual_force_n.x() : std::nan(""));
    r.root_residual_fy_n.push_back(on_plate ? s.root_loads.residual_force_n.y() : std::nan(""));
    r.root_residual_moment_nm.push_back(on_plate ? s.root_loads.residual_moment_nm : std::nan(""));
    push(r.grf_right, s.grf_n[0], s.cop_rel_ankle_x_m[0]);
    push(r.grf_left, s.grf_n[1], s.cop_rel_ankle_x_m[1]);
    push(r.grf_total, s.total_grf_n, std::nan(""));
  }
}

// Winter's measured moments, GRF and CoP at the output samples' fractions of the cycle (the
// default gait is his, on a clock scaled to the subject).
ReferenceOut winter_reference_at(const std::vector<double>& time_s, double stride_s) {
  const DefaultGait& dg = default_gait();
  ReferenceOut ref;
  const double bw = dg.mass_kg * kGravity;
  for (double subject_t : time_s) {
    const double t = winter_time_s(subject_t, stride_s);
    for (int j = 0; j < 3; ++j)
      ref.moments_nm_per_kg[j].push_back(interpolate(dg.angles.time_s, dg.ref_moment_nm[j], t) /
                                         dg.mass_kg);
    ref.grf_right_fx_bw.push_back(interpolate(dg.angles.time_s, dg.ref_fx_n, t) / bw);
    ref.grf_right_fy_bw.push_back(interpolate(dg.angles.time_s, dg.ref_fy_n, t) / bw);
    ref.cop_right_rel_ankle_x_m.push_back(interpolate(dg.angles.time_s, dg.ref_cop_x_m, t));
  }
  return ref;
}

// The stride solved under one processing: the measured feet, the model and its kinematics, the
// kinematic samples and their inverse dynamics (and, in r, what these record of themselves).
struct SolvedStride {
  SubjectModel subject;
  Measured measured;
  ModelledGait g;
  InverseDynamicsOptions opt;
  std::vector<KinematicSample> samples;
  std::vector<InverseDynamicsSample> id;
};

// The refits of the stiffness study and the moment fit, under the request's runtime limits; a
// deadline leaves the analysis standing without them, and the response says so.
void fit_and_refit(const AnalysisRequest& req, const AnalysisControl& control, const Model& model,
                   const GaitKinematics& kin, const std::vector<InverseDynamicsSample>& id,
                   const std::vector<InverseDynamicsSample>& study_samples, const SolvedStride* own,
                   AnalysisResult& r) {
  FitOptions base_fit = req.options.fit;
  if (control.max_evaluations_cap > 0 && base_fit.max_evaluations > control.max_evaluations_cap) {
    base_fit.max_evaluations = control.max_evaluations_cap;
    r.evaluation_cap_hit = true;
  }
  RunControl refit_control = control;
  refit_control.progress = nullptr;  // progress counts the one fit the response shows
  const auto source = [&kin](double t) { return kin.at(t); };
  try {
    run_refits(req, base_fit, refit_control, model, source, id, study_samples, r);
    if (base_fit.method != FitMethod::kNone) {
      FitOptions fo = base_fit;
      fo.support = &id;  // the fit takes the analysis's support choice and split
      r.fit = fit_moments(model, r.events, source, r.time_s, fo, control);
      if (own) {  // the legs off a plate fitted under OrthoGait's own processing, as solved
        fo.support = &own->id;
        const auto own_source = [own](double t) { return own->g.kin.at(t); };
        own_fit_off_plates(
            *r.fit, fit_moments(own->g.model, r.events, own_source, r.time_s, fo, refit_control),
            id, own->id);
      }
    }
  } catch (const FitCancelled& e) {
    if (!e.deadline) throw;
    r.deadline_hit = true;
  }
  r.fit_options = base_fit;
}

// What the result repeats of the request and of the subject's model.
void record_request(const AnalysisRequest& req, const SubjectModel& subject, AnalysisResult& r) {
  r.default_gait = !req.kinematics;
  r.model = req.options.model;
  r.double_support = req.options.double_support;
  r.body_mass_kg = req.subject.mass_kg;
  r.filter_cutoff_hz = req.options.filter_cutoff_hz;
  r.processing = req.options.processing;
  r.processing_choice = req.options.processing_choice;
  r.height_m = req.subject.height_m;
  r.body = subject.body;
  r.segment_lengths = subject.lengths;
  r.segment_lengths_mode = req.options.segment_lengths;
  r.mass_source = subject.mass_source;
  r.mass_detail = subject.mass_detail;
  r.foot_geometry = subject.foot_geometry;
}

// The plausibility of the inverse dynamics' hip path, CoP, feet, vertical force and moment rates,
// into r's warnings; and which foot never landed flat.
void check_inverse_dynamics(const std::vector<KinematicSample>& samples, const GaitAtSamples& gait,
                            const ModelledGait& g, const std::vector<InverseDynamicsSample>& id,
                            AnalysisResult& r) {
  const double stride = r.events.stride_time_s;
  for (auto& w : check_hip_path(samples, id)) r.warnings.push_back(std::move(w));
  for (auto& w : check_predicted_cop(gait, g.body, id)) r.warnings.push_back(std::move(w));
  r.foot_never_flat = feet_never_flat(gait, g.body, id);
  for (auto& w : check_foot_lands_flat(gait, g.body, id, r.foot_never_flat, g.model.preset))
    r.warnings.push_back(std::move(w));
  r.corpus_coverage =
      corpus_coverage(samples, id, r.events, r.time_s, r.height_m, r.foot_never_flat);
  r.cop_off_foot_ankle_error_nm_per_kg = cop_off_foot_ankle_error_nm_per_kg(gait, g.body, id);
  if (cop_off_foot_widening_listed(gait, g.body, id))
    r.corpus_coverage.widened_for.push_back("cop_off_foot");
  for (auto& w : check_predicted_vertical_force(id, g.body.mass_kg, stride))
    r.warnings.push_back(std::move(w));
  for (auto& w : check_moment_rates(id, g.body.mass_kg, stride)) r.warnings.push_back(std::move(w));
}

// The plates' readings at the analysis's samples, each leading foot's zero readings before its
// plate's onset marked not landed (core/landing.hpp).
std::vector<MeasuredGrf> plate_readings(const MeasuredFeet& feet, const std::vector<double>& time_s,
                                        const GaitEvents& events) {
  std::vector<MeasuredGrf> readings = feet.at(time_s);
  mark_not_landed(readings, time_s, events);
  return readings;
}

// The measured ground reactions' plausibility (grf_plausibility.hpp), and the mass their plates
// carry against the mass used (mass_from_plates.hpp) where a force-plate file's plates, or the
// request's per-foot arrays, carry a window whole, the mass named with where it came from.
std::vector<Warning> measured_grf_warnings(const AnalysisRequest& req, const MeasuredFeet& feet,
                                           const std::vector<MeasuredGrf>& readings,
                                           const GaitAtSamples& gait, const Body& body,
                                           const AnalysisResult& r) {
  std::vector<Warning> out = check_measured_grf(feet, readings, gait, body);
  if (readings.empty()) return out;
  const std::string& file = req.subject.mass_from_file;
  const std::string source = file.empty() ? "subject.mass_kg" : "not given: the C3D file's " + file;
  const std::vector<PlateAssignment> contacts =
      req.grf_plates ? r.plates : array_contacts(feet, r.events);
  const auto windows = plate_mass_windows(contacts, readings, r.time_s, r.events);
  if (auto w = mass_plates_warning(windows, r.body_mass_kg, source)) out.push_back(*w);
  return out;
}

SolvedStride solved_stride(const AnalysisRequest& req, AnalysisResult& r) {
  SubjectModel subject = subject_model(req);
  const Body& table_body = subject.body;
  record_request(req, subject, r);
  const std::optional<KinematicsInput> kinematics = with_hip_centres(req, r);
  const GaitKinematics measured_kin(stride_angles(req, kinematics, table_body, r), r.events,
                                    req.options.filter_cutoff_hz);
  const int n = req.options.samples;
  const double stride = r.events.stride_time_s;
  for (int k = 0; k < n; ++k) {
    r.percent_gait_cycle.push_back(100.0 * k / (n - 1));
    r.time_s.push_back(stride * k / (n - 1));
  }
  // The plates' reader places each CoP against the ankles, which the HAT's correction leaves.
  Measured measured = measured_feet(req, measured_kin, table_body, r);
  ModelledGait g = modelled_gait(req, table_body, measured_kin, measured.feet, r);
  InverseDynamicsOptions opt;
  opt.split = req.options.double_support;
  if (measured.feet.any())
    opt.measured_at_times = plate_readings(measured.feet, r.time_s, g.kin.events());
  if (r.hat_correction) opt.cop_prior = r.hat_correction->prior;
  std::vector<KinematicSample> samples = g.kin.sample(r.time_s);
  auto id = inverse_dynamics(g.model, g.kin, r.time_s, samples, opt);
  return {std::move(subject), std::move(measured), std::move(g),
          std::move(opt),     std::move(samples),  std::move(id)};
}

// Under the lab's processing, the stride solved with OrthoGait's own (the kinematics and plates
// at the default cut-off), whose legs off a plate the analysis takes (legs_off_plates.hpp); none
// under any other processing.
std::optional<SolvedStride> own_processing(const AnalysisRequest& lab_req) {
  if (lab_req.options.processing != Processing::kPlugInGait) return std::nullopt;
  AnalysisRequest own = lab_req;
  own.options.processing = Processing::kDefault;
  own.options.filter_cutoff_hz = kDefaultFilterCutoffHz;
  own.options.plate_filter_cutoff_hz.reset();
  AnalysisResult scratch;
  return solved_stride(own, scratch);
}

AnalysisResult analyze_once(const AnalysisRequest& req, const AnalysisControl& control) {
  AnalysisResult r;
  SolvedStride solved = solved_stride(req, r);
  const SubjectModel& subject = solved.subject;
  const Measured& measured = solved.measured;
  const ModelledGait& g = solved.g;
  const InverseDynamicsOptions& opt = solved.opt;
  const std::vector<KinematicSample>& samples = solved.samples;
  const double stride = r.events.stride_time_s;
  for (const auto& p : phases(r.events))
    r.phases.push_back({p.kind, p.root, 100 * p.start_s / stride, 100 * p.end_s / stride});
  // Under the lab's processing its own inverse dynamics stays the fit's support: the fit tracks
  // its kinematics (the legs off a plate are fitted under OrthoGait's own, fit_and_refit).
  const std::optional<SolvedStride> own = own_processing(req);
  const std::vector<InverseDynamicsSample> lab_id =
      own ? solved.id : std::vector<InverseDynamicsSample>{};
  if (own) own_processing_off_plates(solved.id, own->id);
  const std::vector<InverseDynamicsSample>& id = solved.id;
  record_kinematics(samples, subject.body, r);
  const GaitAtSamples gait{r.events, r.time_s, r.reference_angle_rad};
  r.warnings = measured.warnings;
  for (auto& w : processing_warnings(req)) r.warnings.push_back(std::move(w));
  for (auto& w : measured_grf_warnings(req, measured.feet, opt.measured_at_times, gait, g.body, r))
    r.warnings.push_back(std::move(w));
  r.warnings.insert(r.warnings.begin(), subject.warnings.begin(), subject.warnings.end());
  if (req.kinematics)
    r.warnings.insert(r.warnings.begin(), req.kinematics->warnings.begin(),
                      req.kinematics->warnings.end());
  r.warnings.insert(r.warnings.end(), r.stride.warnings.begin(), r.stride.warnings.end());

  check_inverse_dynamics(samples, gait, g, id, r);
  record_inverse_dynamics(id, r);
  if (r.default_gait) r.reference = winter_reference_at(r.time_s, stride);
  if (req.kinematics && req.kinematics->lab)
    r.lab_reference = lab_reference(*req.kinematics->lab, r.stride.start_s, r);
  if (r.lab_reference)
    if (auto w = lab_axes_warning(*r.lab_reference)) r.warnings.push_back(std::move(*w));
  if (r.lab_reference)
    if (auto w = lab_swing_warning(*r.lab_reference)) r.warnings.push_back(std::move(*w));
  if (req.kinematics) r.marker_set = req.kinematics->marker_set;
  r.ankle_angle_offset_rad = r.default_gait ? default_gait().published_ankle_offset_rad : 0.0;

  const auto study_samples = in_study_angles(id, r.default_gait, stride);
  study_orthosis(req, study_samples, r);
  fit_and_refit(req, control, g.model, g.kin, own ? lab_id : id, study_samples,
                own ? &*own : nullptr, r);
  for (auto& w : check_fit_agreement(r)) r.warnings.push_back(std::move(w));
  r.fit_identification = fit_identification(r, g.model, samples, id);
  finish_report(r);
  require_finite(r);
  return r;
}

// Plates the nearest-foot rule mapped and a plausibility finding refuses are left out, each
// at most once, and the analysis runs again without them; if that leaves no plate under a foot,
// the first finding stands (it then concerns every plate: the request's units or mass, or a file
// whose plates cannot be read).
AnalysisResult analyze_leaving_out_plates(const AnalysisRequest& req,
                                          const AnalysisControl& control) {
  std::optional<AnalysisRequest> without;
  std::vector<Warning> left_out;
  std::optional<RequestError> first;
  for (;;) {
    const AnalysisRequest& current = without ? *without : req;
    try {
      AnalysisResult r = analyze_once(current, control);
      const bool any_plate = std::any_of(r.plates.begin(), r.plates.end(),
                                         [](const PlateAssignment& a) { return a.foot; });
      if (first && !any_plate) throw *first;
      r.warnings.insert(r.warnings.begin(), left_out.begin(), left_out.end());
      return r;
    } catch (const ImplausiblePlates& e) {
      if (!first) first = RequestError(e);
      if (!current.grf_plates) throw;
      if (!without) without = req;
      auto& out = without->grf_plates->left_out;
      for (const std::string& plate : e.plates) {
        if (std::find(out.begin(), out.end(), plate) != out.end()) throw;  // never loop
        out.push_back(plate);
      }
      std::string why = e.what();
      if (!why.empty() && why.back() != '.' && why.back() != '?') why += '.';
      left_out.push_back({"plate_left_out",
                          why + " Left out: no grf.plate_to_foot mapped it, and the nearest foot "
                                "cannot have stood on it as it reads; map it there to insist",
                          e.field});
    }
  }
}

// Which foot's heel strike starts the stride analysed, and whether kinematics.stride_side asked
// for it.
struct StrideSide {
  Side lead = Side::kRight;
  bool asked = false;
};

// The side kinematics.stride_side asks for; else the left where a recording holds no complete
// right stride but a left one (the file's events, or the detected ones, as recorded_stride reads
// them); else the right (given events and a file of one stride are a right stride).
StrideSide chosen_stride_side(const AnalysisRequest& req) {
  if (!req.kinematics) return {};
  const KinematicsInput& k = *req.kinematics;
  if (k.stride_side) return {*k.stride_side, true};
  if (!k.recording || k.events) return {};
  const BothFeetEvents ev = recording_events(k, segment_angles(k), subject_model(req).body).used;
  const bool left_only =
      complete_strides(ev).empty() && !complete_strides(feet_swapped(ev)).empty();
  return {left_only ? Side::kLeft : Side::kRight, false};
}

// The warning of a stride that starts at the left heel strike, and why it was that one.
Warning left_stride_warning(const StrideSide& side, const AnalysisResult& r) {
  return {
      "left_stride",
      std::string(side.asked ? "kinematics.stride_side asks for a left stride"
                             : "the recording holds no complete right stride (a right heel strike "
                               "to the next) but a left one") +
          ": the stride analysed runs from the left heel strike at " +
          std::to_string(r.stride.start_s) +
          " s to the next (events.stride_starts_with), so percent_gait_cycle and time_s "
          "start there; it was solved with the left leg leading, as the right leads a right "
          "stride, and every left and right in the response names the real foot",
      "kinematics"};
}

// A left stride is the mirrored request's right one (analysis/mirrored_sides.hpp): solved so,
// and mirrored back; a refusal then names the real feet too.
AnalysisResult analyze_side(const AnalysisRequest& req, const AnalysisControl& control) {
  const StrideSide side = chosen_stride_side(req);
  if (side.lead == Side::kRight) return analyze_leaving_out_plates(req, control);
  AnalysisRequest m = mirrored(req);
  m.kinematics->stride_side = Side::kRight;  // the mirror's right stride, and no other
  try {
    AnalysisResult r = mirrored_back(analyze_leaving_out_plates(m, control), req);
    r.warnings.insert(r.warnings.begin(), left_stride_warning(side, r));
    return r;
  } catch (const RequestError& e) {
    throw mirrored_back(e, req);
  }
}

}  // namespace

// The processing chosen once (processing_choice.hpp), for either side's stride; auto's lab
// processing falls back to the default where no plate met a stance.
AnalysisResult analyze(const AnalysisRequest& req, const AnalysisControl& control) {
  const ProcessingChoice choice = choose_processing(req);
  try {
    return analyze_side(with_processing(req, choice), control);
  } catch (const NoPlateMetAStance&) {
    return analyze_side(with_processing(req, no_plate_met_a_stance(choice)), control);
  }
}

std::string events_set_aside_note(const KinematicsInput& k) {
  for (const Warning& w : k.warnings)
    if (w.code == "file_events_incomplete")
      return ". The file's own events (EVENT group) were set aside, holding no complete stride, "
             "and these were detected from the kinematics";
  return "";
}

std::string frames_left_out_note(const KinematicsInput& k) {
  for (const Warning& w : k.warnings)
    if (w.code == "frames_left_out") return ". " + w.message;
  return "";
}

}  // namespace og::api
