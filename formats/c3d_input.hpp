#pragma once
// A C3D trial (c3d_file.hpp) as the request's inputs: its markers through the marker set
// (marker_set.hpp) into the sagittal paths the .trc path also gives (trc_text.hpp), and its force
// plates into the lab-frame plate series a GRF .mot also gives (PlateGrfInput, then plate_grf).
//
// C3D labs' frames differ (Z up is usual, the walking direction X or Y, either sign), so the
// sagittal plane is found from the markers: up is the lab axis along which the hip lies above the
// heel, forward the other axis along which the forefoot lies ahead of the heel (both averaged
// over the trial). Markers and plates are projected onto those two axes; the lateral one is unused.
#include <string>

#include "analysis/types.hpp"
#include "c3d_file.hpp"
#include "trc_text.hpp"

namespace og::api {

struct LabAxes {
  int forward = 0, up = 2;  // lab axis index: 0 X, 1 Y, 2 Z
  double forward_sign = 1, up_sign = 1;
  std::string text() const;  // "forward +X, up +Z"
};

struct C3dMarkers {
  MarkerTrajectories markers;  // the landmarks' markers only, (forward, up) in m
  LabAxes axes;
  std::vector<std::string> ignored_labels;  // the file's other points
};

// The markers the marker set names, the first of each landmark's names that the file has (a
// "Subject:" prefix on a label is dropped). Those markers must be present in every frame: a gap
// is an error naming the marker and the frame. Time: (first frame - 1 + i) / POINT:RATE.
C3dMarkers markers_from_c3d(const C3dFile& f, const std::string& field);

// FORCE_PLATFORM: types 2 and 4 (six channels Fx, Fy, Fz, Mx, My, Mz in the plate's axes;
// type 4 through its CAL_MATRIX), CORNERS (lab frame, point units) and ORIGIN (the transducer's
// offset from the surface centre, plate axes; sign as ezc3d and most readers take it: z made
// negative, below the surface). The centre of pressure is (-My, Mx) / Fz about the surface centre;
// the force on the body is minus the plate's (a plate measures what presses on it), and a plate
// whose vertical force points down throughout is taken as already reversed (a warning says so).
// Plates are named plate_1, plate_2, ... in FORCE_PLATFORM order; the series is at the analog
// rate, on the markers' clock. Errors name `field` and the parameter, plate or channel.
PlateGrfInput plates_from_c3d(const C3dFile& f, const LabAxes& axes, const std::string& field);

}  // namespace og::api
