#pragma once
// Force plates in the lab frame turned into the per-foot ground reactions the analysis takes
// (MeasuredFeet: force and CoP relative to that foot's ankle, on the analysed stride's clock). Each
// loaded interval of a plate (a contact) goes to a foot: the one grf.plate_to_foot names, or the
// foot whose centre (midway between heel and toe, from the model's forward kinematics of the
// motion) lies nearest the CoP over the contact. Each contact is taken whole from the file's
// frames, also where it crosses the stride's edges, and its force low-pass filtered with the
// kinematics' gain and cutoff by default, so that measured forces and modelled accelerations keep
// the same frequency content; its CoP is filtered over its loaded samples only (plate_grf.cpp
// says how). A lab's own processing may be asked for instead (PlateFilter): another cutoff, or
// the forces raw as Plug-in Gait and OpenSim's inverse dynamics take them.
#include <array>
#include <optional>
#include <vector>

#include "core/anthropometry.hpp"
#include "core/gait_kinematics.hpp"
#include "measured_feet.hpp"
#include "types.hpp"

namespace og::api {

// A plate carries a foot where its vertical force exceeds this: a foot's contact begins and ends
// here, and the readers judge a plate's sign and frame on the samples above it. Drift and
// cross-talk on an idle plate stay under it.
constexpr double kPlateLoadedN = 20;

// How the plates are filtered. cutoff_hz > 0: the kinematics' Butterworth gain at that cutoff
// (the default: the kinematics' own). 0: raw, each channel taken at the kinematics' frames
// (frame_times_s, the file's clock) and linear between them: the frame's own analog sample, as
// Plug-in Gait's and OpenSim's inverse dynamics read the plates at each frame. Sampling the raw
// 1000+ Hz signal at any other time would alias the same way; averaging it over the frame would be
// a filter the labs do not apply. Without frame times (none known), the raw samples themselves.
struct PlateFilter {
  double cutoff_hz = 6;
  std::vector<double> frame_times_s;
};

struct FeetFromPlates {
  MeasuredFeet feet;  // a foot without a contact is absent; findings name the plates and field
  std::vector<PlateAssignment> contacts;
  std::vector<Warning> warnings;
};

// kin: the analysed stride's kinematics (time 0 = its right heel strike, which is stride_start_s
// in the file's time base); it must carry the hip path, the lab position the legs hang from.
// RequestError (422 on grf.text) when the file does not overlap the stride or no hip path is
// known; (400 on grf.plate_to_foot) when the mapping and the file's plates differ.
FeetFromPlates grf_from_plates(const PlateGrfInput& plates, const GaitKinematics& kin,
                               const Body& body, double stride_start_s, const PlateFilter& filter);

// A .mot's pelvis_tx/ty is OpenSim's pelvis origin, which the models place some 7 cm in front of
// and above the hip joint centre. With a force-plate file, the plates' CoP relative to the ankle
// carries any error of the hip centre: the warning says how the centres were placed when that was
// not from the lab's own model (hips: analysis/hip_centres.hpp; nullopt: not placed); nullopt for
// other kinematics and with the lab's .osim.
std::optional<Warning> pelvis_origin_warning(const KinematicsInput& kinematics,
                                             const std::optional<HipCentrePlacement>& hips);

}  // namespace og::api
