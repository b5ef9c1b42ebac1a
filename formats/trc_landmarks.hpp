#pragma once
// A .trc file's clinical marker set (Plug-in Gait / Helen Hayes / CGM, Codamotion, Qualisys CAST,
// BTS' Davis protocol: clinical_landmarks.hpp) read as a C3D trial's is: the same landmarks, joint
// centres and lab axes (marker_landmarks.hpp), from the markers' 3-D paths. The trochanter sets
// stay with marker_kinematics.hpp, on the .trc's own frame (X forward, Y up).
#include <optional>
#include <string>
#include <vector>

#include "clinical_landmarks.hpp"
#include "marker_landmarks.hpp"
#include "trc_text.hpp"

namespace og::api {

struct TrcLandmarks {
  SagittalLandmarks sagittal;
  std::vector<std::string> ignored_markers;  // the file's markers no landmark used
};

// nullopt where the names are not a clinical set. `given`: the request's subject measurements
// (leg length, knee and ankle widths, marker diameter, ...), which a .trc cannot carry; where it
// gives none the clinical models' regressions stand in, said in the marker set's report. The lab's
// up and forward axes are found from the hip, heel and forefoot as for a C3D trial. Rows at the
// start or end where a landmark is unknown (its marker's gap, a Z cell empty) are left out, with
// the warning frames_left_out naming why, as a C3D trial's frames are; fewer than 20 rows left is
// a RequestError on `field` naming the first unknown landmark and its marker's cell.
std::optional<TrcLandmarks> clinical_trc_landmarks(const MarkerTrajectories& m,
                                                   const SubjectMeasurements& given,
                                                   const std::string& field);

// Whether the axes are the .trc's own convention (OpenSim's ground frame: up +Y, forward +X or,
// walked the other way, -X), with which a force-plate .mot recorded alongside agrees.
bool opensim_frame(const LabAxes& axes);

}  // namespace og::api
