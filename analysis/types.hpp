#pragma once
// Request and response types of the analysis, in native units (SI inside; api/request_json and
// api/response_json convert degrees and name every field with its unit).
#include <array>
#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/anthropometry.hpp"
#include "core/chain.hpp"
#include "core/cop_prior.hpp"
#include "core/gait_cycle.hpp"
#include "core/hat_com_calibration.hpp"
#include "core/inverse_dynamics.hpp"
#include "core/moment_fit.hpp"
#include "core/quasi_stiffness.hpp"
#include "core/stiffness.hpp"
#include "corpus_coverage.hpp"
#include "walk_criteria.hpp"

namespace og::api {

// Why a request was rejected, in the caller's terms; only server/ maps a kind to an HTTP status.
enum class ErrorKind {
  kBadRequest,            // malformed or out of range: the request itself is wrong
  kUnprocessable,         // well formed, but its gait cannot be analysed
  kTooLarge,              // over a stated size limit
  kNotFound,              // names something that does not exist
  kUnsupportedMediaType,  // not in a form the service reads
  kInternal,              // the service failed on a valid request
};

// A rejected request: what is wrong, and the field (JSON path) it is about.
struct RequestError : std::runtime_error {
  std::string code, field;
  ErrorKind kind;
  RequestError(std::string code_, std::string field_, const std::string& message,
               ErrorKind kind_ = ErrorKind::kBadRequest)
      : std::runtime_error(message),
        code(std::move(code_)),
        field(std::move(field_)),
        kind(kind_) {}
};

// Suspicious but analysable input, or a limit of the method the answer must carry.
struct Warning {
  std::string code, message, field;
};

struct SubjectInput {
  double height_m = 0, mass_kg = 0;
  SegmentLengthOverrides lengths;
  std::optional<double> age_years;  // under 18: a paediatric mass table (analysis/subject_model)
  // Where mass_kg came from: empty where the request gave it, else the kinematics' C3D parameter
  // it was taken from (e.g. "PROCESSING:BODYMASS"; the request then also warns subject_from_file).
  std::string mass_from_file;
};

enum class AngleFormat { kSegmentAngles, kJointAngles };

// An OpenSim .mot's pelvis: its origin's path (lab frame, m) and its rotations (deg, about z, then
// x, then y, body-fixed, as gait2392's and Rajagopal's ground_pelvis joints turn), from which the
// hip joint centres are placed (analysis/hip_centres.hpp). Absent coordinates are zeros.
struct PelvisPose {
  std::vector<double> tx_m, ty_m, tz_m, tilt_deg, list_deg, rotation_deg;
};

// Per-frame positions (lab frame, sagittal plane, m) of one leg's joint centres, or of the
// landmark markers that stand for them, at KinematicsInput::time_s; empty where unknown. Any
// reader fills them (a marker set's landmarks, a file's own joint centres, centres computed from
// a clinical marker set): the subject's segment lengths are measured on them
// (analysis/subject_model.hpp).
struct LegCentres {
  std::vector<Vec2> hip, knee, ankle, heel, toe;
  std::vector<Vec2> forefoot;  // the forefoot marker that turns the foot (toe tip or metatarsal)
};
struct SagittalCentres {
  std::array<LegCentres, 2> legs;  // [right, left]
  // What they are, in words for the response: "landmark markers (trochanter, lateral epicondyle,
  // lateral malleolus)", "the file's joint centres (RHJC, RKJC, RAJC)", ...
  std::string source;
  // Why the foot's length is not measured though the foot has markers (empty otherwise).
  std::string foot_note;
};

// The lab's scaled model reduced to what the planar model takes (formats/osim_segments.hpp).
struct LabModel {
  std::string name;
  double total_mass_kg = 0;
  Eigen::Vector3d hip_r_in_pelvis_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d hip_l_in_pelvis_m = Eigen::Vector3d::Zero();
  double thigh_length_m = 0, shank_length_m = 0;
  Segment thigh, shank, hat, foot;  // body frames of core/anthropometry.hpp
};

inline constexpr double kMinMarkerLengthM = 0.05, kMaxMarkerLengthM = 2.0;

// How a marker file's landmarks were obtained (formats/clinical_landmarks): per landmark
// ("hip_r", ...), source "file" (a centre the lab's software wrote), "computed" (a clinical
// model's centre from markers) or "marker" (a surface marker stands for it), how, and from which
// of the file's points.
struct LandmarkSource {
  std::string landmark, source, method;
  std::vector<std::string> points;
};

struct MarkerSetReport {
  std::string recognised;  // the marker set the file's names belong to, in words
  std::string lab_name;    // the set the lab's software names (C3D SUBJECTS:MARKER_SETS), if any
  std::vector<LandmarkSource> landmarks;
  std::vector<std::string> notes;  // assumptions made (a default marker diameter, ...)
};

// Each side's joint centres and foot points frame by frame, on the recording's clock, in m on
// the sagittal axes the file was read with: [0] forward, [1] up, [2] lateral (right-handed).
struct JointCentreTracks {
  struct Leg {
    std::vector<std::array<double, 3>> hip_m, knee_m, ankle_m, heel_m, toe_m;
  };
  std::vector<double> time_s;
  std::array<Leg, 2> legs;  // [right, left]
};

// The lab's own model outputs its file carries (C3D points such as RAnkleMoment, RKneeAngles), on
// the recording's clock, converted to this project's units and signs (moments: hip extensor +,
// knee extensor +, ankle plantarflexor +, N·m/kg; angles: hip and knee flexion +, ankle
// dorsiflexion +). NaN where the lab wrote none (e.g. outside the plates).
struct LabResults {
  std::string source;  // the lab's model, in words
  std::vector<double> time_s;
  std::map<std::string, std::vector<double>> moment_nm_per_kg, angle_deg;  // "ankle_r", ...
  std::map<std::string, std::string> points;  // "moment.ankle_r" -> the file's point label
  // "knee_r", "hip_r", ...: per frame, the angle (deg) between the axis the lab resolves that
  // joint's flexion moment about (Plug-in Gait: the distal segment's, the file's *TIO->*TIL,
  // *FEO->*FEL) and the lab's lateral axis ours are resolved about; NaN where absent.
  std::map<std::string, std::vector<double>> flexion_axis_tilt_deg;
  // "knee_r", "hip_r", ...: per frame, the lab's whole 3-D moment (its X, Y and Z about the distal
  // segment's axes) resolved about the lab's lateral axis, the one ours are about: the
  // like-for-like reference where the file carries the 3-D moment and the segment's axes; NaN where
  // absent.
  std::map<std::string, std::vector<double>> moment_about_lateral_axis_nm_per_kg;
};

// A file's own gait events (C3D EVENT group: Foot Strike / Foot Off per side), in its time base.
struct FileEvents {
  std::array<std::vector<double>, 2> heel_strike_s, toe_off_s;  // [right, left], time order
};

// The subject as a kinematics file gives it, each value with the parameter it was read from
// (e.g. "PROCESSING:BODYMASS").
struct FileSubject {
  std::optional<double> mass_kg, height_m;
  std::string mass_from, height_from;
};

struct KinematicsInput {
  AngleFormat format = AngleFormat::kSegmentAngles;
  std::vector<double> time_s;  // from percent_gait_cycle and stride_time_s when given that way
  std::map<std::string, std::vector<double>> angles_deg;
  // Optional hip paths (lab frame): the right hip, whose markers the trunk angle shares, and the
  // left one (absent: the right one stands for both).
  std::vector<double> hip_x_m, hip_y_m, hip_l_x_m, hip_l_y_m;
  // .mot: the pelvis the hip paths are placed from (the paths above then hold its origin until
  // the analysis places the hip joint centres).
  std::optional<PelvisPose> pelvis;
  // .mot: every column by coordinate name as the file holds it (rotations times mot_to_deg are
  // deg), so that a lab's .osim can pose its own model (formats/osim_pose.hpp).
  std::map<std::string, std::vector<double>> mot_coordinates;
  double mot_to_deg = 1.0;
  std::optional<SagittalCentres> sagittal_centres;  // the recording's own geometry, if any
  std::vector<std::string> landmark_markers;        // a marker trial: the names its landmarks used
  // Optional distances between a thigh's or shank's markers (thigh_r, shank_r, thigh_l, shank_l):
  // with them those segments stretch as the markers do (options.segment_lengths).
  std::map<std::string, std::vector<double>> marker_lengths_m;  // each within the range below
  // Given events, in the series' time base (stride_time_s: to the next right heel strike);
  // absent: detected from the angles (core/gait_events).
  std::optional<GaitEvents> events;
  // false: the series are one stride from right heel strike to the next (the array forms, a CSV
  // in percent of the cycle). true: a recording (csv/mot with a time column) of any number of
  // strides, from which one is cut: the stride_index-th complete one (default the first), or the
  // one the given events name.
  bool recording = false;
  std::optional<int> stride_index;
  // Which foot's heel strike starts the stride to cut (kinematics.stride_side); absent: the right
  // where the recording holds a complete right stride, else the left.
  std::optional<Side> stride_side;
  std::vector<std::string> ignored_columns;  // .mot coordinates the planar model does not use
  // .mot: the OpenSim model family whose signs were used (gait2392, rajagopal), what decided it
  // (given, header, coordinate_set, knee_sign, default) and the evidence in words.
  std::string convention_used, convention_decided_by, convention_evidence;
  std::string lab_axes;  // C3D, a clinical .trc: the lab axes the sagittal plane was taken from
  // A marker file (.trc) walked towards -X: its frame was turned 180 deg about up (X -> -X), and a
  // force-plate file recorded with it is turned the same way (api/request_json).
  bool turned_about_up = false;
  // A .trc whose markers put up or forward on other axes than its convention's (up +Y, forward
  // +-X): read on the axes found (lab_axes), which a force-plate file's Y-up frame is not.
  bool markers_off_opensim_frame = false;
  std::vector<Warning> warnings;  // suspicious but readable, found while reading the input
  // A C3D trial: its marker set, joint centres, the lab's own results and events, where it has
  // them.
  std::optional<MarkerSetReport> marker_set;
  std::optional<JointCentreTracks> joint_centres;
  std::optional<LabResults> lab;
  std::optional<FileEvents> file_events;  // used unless events are given (EventsSource::kFile)
  FileSubject file_subject;               // a C3D trial's, where the lab entered it
};

enum class EventsSource { kDefaultGait, kGiven, kDetected, kFile };

// Which stride of the request's kinematics was analysed, and where its events came from.
struct StrideOrigin {
  EventsSource events = EventsSource::kDefaultGait;
  double start_s = 0;  // its first heel strike, in the request's time base
  // The foot whose heel strike starts the stride (0 % of the cycle): the right, or the left where
  // the stride analysed is a left one (analysis/mirrored_sides.hpp).
  Side lead = Side::kRight;
  std::optional<int> index;  // detected in a recording: which complete stride
  int complete_strides = 0;  // detected in a recording: how many there were
  std::vector<std::string> ignored_columns;
  std::string convention_used, convention_decided_by, convention_evidence;  // .mot only
  std::string lab_axes;                                                     // C3D only
  std::vector<Warning> warnings;  // the file's events against the kinematics
};

// A measured ground reaction for one foot, over any part of the cycle.
struct GrfInput {
  std::vector<double> percent_gait_cycle, fx_n, fy_n, cop_rel_ankle_x_m, cop_rel_ankle_y_m;
};

// One force plate of an OpenSim external-loads file, in the file's global (lab) frame: the force
// of the ground on whatever stands on it and its point of application (m), at the file's times.
struct PlateSeries {
  std::string name;  // the columns' stem: "ground_force", "1_ground_force", "l_ground_force"
  std::vector<double> fx_n, fy_n, cop_x_m, cop_y_m;
};

// A force-plate file with its plates named, and how they map to feet (empty: from the kinematics).
struct PlateGrfInput {
  std::vector<double> time_s;  // in the kinematics' time base
  std::vector<PlateSeries> plates;
  std::vector<std::string> ignored_columns;  // torques, out-of-plane components, unknown columns
  std::map<std::string, std::optional<Side>> plate_to_foot;  // nullopt: the plate is not used
  // Plates the analysis left out itself: under no foot it could have carried (analyze()).
  std::vector<std::string> left_out;
  std::string field = "grf.text";  // the request field holding the plates' file, for errors
  // The request's legs swapped (analysis/mirrored_sides.hpp): a plate named for the right foot
  // stood under the model's left.
  bool names_mirrored = false;
  std::vector<Warning> warnings;  // found while reading the file
};

// One loaded interval of a plate within the analysed stride, the foot it was given to, and why.
struct PlateAssignment {
  std::string plate;
  std::optional<Side> foot;       // nullopt: mapped to none
  std::string decided_by;         // "given" (grf.plate_to_foot), "nearest_foot" or "left_out"
  double start_s = 0, end_s = 0;  // in the stride's time (0 = its right heel strike)
  double mean_distance_m = 0;     // the CoP's mean fore-aft distance from that foot's centre
};

enum class SegmentLengthMode { kRecording, kMarkers, kHeight };

// A lab software's own processing, asked for by name to reproduce that lab's numbers
// (options.processing; docs/plate_filtering.md): kDefault is ours (equal cut-offs at the options'
// kinematics cutoff); kPlugInGait is Vicon Nexus's Plug-in Gait pipeline: its markers are
// filtered once, before modelling, and what the C3D carries is that output, so the kinematics take
// the least filtering they allow (kPlugInGaitKinematicsCutoffHz), and the plates are raw at the
// frames.
// kAuto (options.processing left out) chooses between them per request
// (analysis/processing_choice.hpp): the lab's where a C3D carries its Plug-in Gait outputs and its
// plates solve the stance, ours otherwise.
enum class Processing { kDefault, kPlugInGait, kAuto };
inline constexpr double kPlugInGaitKinematicsCutoffHz = 30.0;  // options.filter_cutoff_hz's top
inline constexpr double kDefaultFilterCutoffHz = 6.0;          // ours: kinematics and plates

// Which processing ran and why: what options.processing asked (kAuto where it was left out), the
// one that ran, and the rule that decided it, as a code (model.filtering.processing_decided_by)
// and in words.
struct ProcessingChoice {
  Processing requested = Processing::kAuto;
  Processing ran = Processing::kDefault;
  std::string decided_by = "no_lab_outputs";
  std::string reason;
};

struct AnalysisOptions {
  Preset model = Preset::kFoot7;
  double filter_cutoff_hz = kDefaultFilterCutoffHz;
  // The force-plate file's own low-pass (Hz): nullopt (the default) filters the plates with the
  // kinematics' cutoff, as the equal cut-offs Bisseling & Hof 2006 and Kristianslund et al. 2012
  // recommend; 0 takes the plates raw, sampled at the kinematics' frames, as Plug-in Gait and
  // OpenSim's inverse dynamics do (a lab reproducing its own numbers; docs/plate_filtering.md).
  std::optional<double> plate_filter_cutoff_hz;
  // What options.processing asked; once chosen (processing_choice.hpp) the one that runs, set
  // with the two cut-offs it implies, and why in processing_choice.
  Processing processing = Processing::kAuto;
  bool cutoff_given = false;  // options.filter_cutoff_hz or plate_filter_cutoff_hz was named
  ProcessingChoice processing_choice;
  DoubleSupportSplit double_support = DoubleSupportSplit::kFootContact;
  bool calibrate_hat_com = true;  // core/hat_com_calibration: the CoP kept on the stance foot
  bool cop_prior = true;  // core/cop_prior: the HAT's acceleration reconciled with the foot's CoP
  bool follow_marker_lengths = true;  // thighs and shanks stretch as their markers, when known
  // Where the rigid segment lengths come from (analysis/subject_model.hpp): the recording's own
  // (its joint centres or landmark markers, a static trial, the lab's .osim) where it has them,
  // else the height; `markers`: the height's, stretched as the markers (follow_marker_lengths);
  // `height`: the height's, rigid.
  SegmentLengthMode segment_lengths = SegmentLengthMode::kRecording;
  int samples = 101;
  FitOptions fit;  // how it runs (threads, progress, cancel, deadline): AnalysisControl
  StiffnessOptions stiffness;
  int refit_points = 0;  // > 0: recompute J at this many K by refitting with the spring inside
};

// How a caller watches and stops a long analysis (the server's jobs).
// How an analysis runs (threads, progress, cancel, deadline: core's RunControl, for the fit and
// the refits) and its compute budget: past the deadline the analysis returns without the fit and
// refits and says so; the fit's evaluations are capped.
struct AnalysisControl : RunControl {
  long max_evaluations_cap = 0;  // 0: no cap
};

struct AnalysisRequest {
  SubjectInput subject;
  std::optional<KinematicsInput> kinematics;
  std::array<std::optional<GrfInput>, 2> grf;   // [right, left]
  std::optional<PlateGrfInput> grf_plates;      // instead of grf: a force-plate file
  std::optional<LabModel> lab_model;            // the lab's scaled .osim ("model")
  std::optional<SagittalCentres> static_trial;  // a static trial's landmarks ("static")
  AnalysisOptions options;
};

struct ForceSeries {
  std::vector<double> fx_n, fy_n, cop_rel_ankle_x_m;
};

struct PhaseOut {
  PhaseKind kind;
  Side leading;  // double support: the leading foot; single support: the stance foot
  double start_pct, end_pct;
};

struct ReferenceOut {  // Winter's measured values on the response's axis (default gait only)
  std::array<std::vector<double>, 3> moments_nm_per_kg;  // ankle_r, knee_r, hip_r
  std::vector<double> grf_right_fx_bw, grf_right_fy_bw, cop_right_rel_ankle_x_m;
};

// The lab's own results (LabResults) on the response's samples, and how far ours are from them:
// per joint, the RMS of ours minus the lab's over that leg's stance samples solved bottom-up from
// a measured plate where the lab has a value (the moments), or over every sample (the angles).
struct LabReferenceOut {
  std::string source;
  std::map<std::string, std::vector<double>> moments_nm_per_kg, angles_deg;  // NaN: none there
  std::map<std::string, double> rms_difference_nm_per_kg, angle_rms_difference_deg;
  std::map<std::string, int> compared_samples;  // per joint, the moment samples compared
  std::map<std::string, std::string> points;
  // Per joint, the median over the compared samples of LabResults::flexion_axis_tilt_deg.
  std::map<std::string, double> flexion_axis_tilt_deg;
  // The same from LabResults::moment_about_lateral_axis_nm_per_kg (the like-for-like reference):
  // the series, ours minus it over the same kind of samples, and how many.
  std::map<std::string, std::vector<double>> moments_about_lateral_axis_nm_per_kg;
  std::map<std::string, double> rms_difference_about_lateral_axis_nm_per_kg;
  std::map<std::string, int> compared_samples_about_lateral_axis;
  // Per joint, the lab's own moment's frame-to-frame swing over the compared stance (N m/kg RMS,
  // of the series compared: about the lateral axis where there is one), lab_reference.cpp.
  std::map<std::string, double> frame_to_frame_swing_nm_per_kg;
};

// One segment's length as analysed and where it came from: "given" (subject.segment_lengths_m),
// "osim" (the lab's model's joint offsets), "recording" (the median distance of its joint centres
// or landmark markers over the frames; spread_m: their 5-95 % range), "height" (Winter's fraction
// of the stated height).
struct SegmentLengthUsed {
  std::string segment, source, detail;
  double length_m = 0;
  std::optional<double> spread_m, height_scaled_m;
};

// The foot's heel and toe floor points used (foot frame, m) and where they came from
// (analysis/foot_floor_points.hpp): "static_trial", "recording", or "height" (Winter's foot shape
// scaled to the foot's length).
struct FootGeometryUsed {
  std::string source = "height", detail;
  Vec2 heel_m{0, 0}, toe_m{0, 0};
};

// How an OpenSim .mot's pelvis origin became the hip joint centres: the offset (pelvis frame, m)
// and whose it is ("osim": the request's model; "gait2392_scaled"/"rajagopal_scaled": the model
// family's generic offset scaled by the stated height over the generic model's).
struct HipCentrePlacement {
  std::string source;
  Eigen::Vector3d right_m = Eigen::Vector3d::Zero(), left_m = Eigen::Vector3d::Zero();
};

// Per joint and leg phase, whether the fit's tracking determined its moments
// (analysis/fit_agreement.hpp): medians over the phase's samples.
struct FitIdentification {
  int joint = 0;                     // kJointNames order
  std::string phase;                 // single_support | double_support | swing (that leg's)
  int samples = 0;                   // the phase's samples where the joint was simulated
  double sensitivity_deg = 0;        // tracked angles' change per 1 N m/kg over one sample interval
  double tracking_error_deg = 0;     // what the fit left of the tracking (forward check)
  double resolution_nm_per_kg = 0;   // the moment change whose effect equals that error
  double uncertainty_nm_per_kg = 0;  // the moments' validated uncertainty
  double max_difference_nm_per_kg = 0;  // |fitted - inverse dynamics|, largest
  int differing_samples = 0;            // where that difference exceeds the uncertainty
  bool identified = false;              // resolution <= uncertainty
};

struct AnalysisResult {
  double body_mass_kg = 0, height_m = 0;
  double filter_cutoff_hz = 0;
  // How a force-plate file's plates were filtered: their cutoff (Hz; 0: raw at the kinematics'
  // frames); nullopt without a force-plate file.
  std::optional<double> plate_filter_cutoff_hz;
  Processing processing = Processing::kDefault;  // the one that ran
  ProcessingChoice processing_choice;
  Preset model;
  DoubleSupportSplit double_support;
  bool default_gait = false;
  std::optional<HatComCalibration> hat_com;     // when calibrated
  std::optional<HatCorrection> hat_correction;  // when the CoP prior was applied
  bool segments_follow_markers = false;         // the stretch of SegmentAngles::marker_length_m
  Body body;  // the subject's model as analysed (before HAT calibration)
  std::vector<SegmentLengthUsed> segment_lengths;  // per segment: its length and where it came from
  FootGeometryUsed foot_geometry;
  SegmentLengthMode segment_lengths_mode = SegmentLengthMode::kRecording;
  std::optional<HipCentrePlacement> hip_centres;  // .mot: how the hip joint centres were placed
  std::string mass_source = "winter_fractions";   // winter_fractions | osim | jensen_children
  std::string mass_detail;                        // the table and ages, in words
  GaitEvents events;
  StrideOrigin stride;
  std::vector<PhaseOut> phases;
  std::vector<double> percent_gait_cycle, time_s;
  std::array<std::vector<double>, kJointCount> moments_nm;
  std::array<std::vector<bool>, 2> bottom_up;  // per foot: sample solved from measured GRF
  // Where the root foot stood on a plate: the residual the chain needs at its hips (OpenSim's
  // pelvis residual, core/root_loads.hpp), on the HAT; NaN elsewhere.
  std::vector<double> root_residual_fx_n, root_residual_fy_n, root_residual_moment_nm;
  // Per foot: it carried weight from the kinematics alone and never landed flat (toe walking).
  std::array<bool, 2> foot_never_flat{};
  // Per foot and sample: the least ankle moment error its kinematics-only CoP off the foot
  // implies (N m/kg; grf_plausibility.hpp cop_off_foot_ankle_error_nm_per_kg), 0 where on it.
  std::array<std::vector<double>, 2> cop_off_foot_ankle_error_nm_per_kg;
  ForceSeries grf_right, grf_left, grf_total;
  std::vector<PlateAssignment> plates;  // with a force-plate file
  std::optional<ReferenceOut> reference;
  std::optional<LabReferenceOut> lab_reference;  // where the kinematics' file carries the lab's
  std::optional<MarkerSetReport> marker_set;     // a marker file's set and landmark sources
  // How far the moments can be trusted (moment_uncertainty.hpp): per sample and joint, and its
  // RMS over each leg's stance per joint kind (ankle, knee, hip).
  std::vector<std::array<double, kJointCount>> moment_uncertainty_nm_per_kg;
  std::array<double, 3> stance_uncertainty_nm_per_kg{};
  // Where the request lies against the validation corpus, and which widenings of the uncertainty
  // applied (corpus_coverage.hpp).
  CorpusCoverage corpus_coverage;
  // Whether the stride can be a walk (walk_criteria.hpp); nullopt without a hip path.
  std::optional<WalkFigures> walk;
  std::array<std::vector<double>, kSegmentCount> reference_angle_rad;  // filtered, at time_s
  // Each ankle in the lab frame at time_s (model forward kinematics), when a hip path is known.
  std::array<std::vector<Vec2>, 2> ankle_position_m;
  // Each foot's lowest contact point (heel or toe) at time_s, the floor under a stance foot.
  std::array<std::vector<double>, 2> sole_y_m;
  FitOptions fit_options;
  std::optional<FitResult> fit;                       // absent with fit method "none"
  std::vector<FitIdentification> fit_identification;  // with a fit: per joint and leg phase
  StiffnessOptions stiffness_options;
  // The default gait's ankle angle zero: Winter's published angle (A.4), frame by frame; its mean
  // difference from the model's foot - shank is reported (the refit's spring uses it). Zero for
  // the request's own angles.
  double ankle_angle_offset_rad = 0;
  StiffnessStudy stiffness;
  KInterval k_interval_from_moments;  // K* under the moments' validated uncertainty
  Verdict verdict = Verdict::kIdentifiable;
  std::string verdict_reason;                           // the verdict in words (report.hpp)
  std::array<StanceQuasiStiffness, 2> quasi_stiffness;  // [right, left] ankle
  struct Refit {
    double k_nm_per_rad, j_fast_nm_s, j_refit_nm_s;
    std::array<double, kJointCount> j_refit_per_joint_nm_s;  // what the element takes or adds
  };
  std::vector<Refit> refit;
  // Every warning: the input's, the checks', and the method's limits (report.hpp), in that order.
  std::vector<Warning> warnings;
  bool deadline_hit = false;        // the fit (or refit) was stopped by the deadline
  bool evaluation_cap_hit = false;  // the requested max_evaluations was lowered to the cap
};

}  // namespace og::api
