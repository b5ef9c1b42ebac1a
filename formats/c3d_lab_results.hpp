#pragma once
// The lab's own model outputs a C3D trial carries as points (Vicon Plug-in Gait, pyCGM2's CGM):
// RHipMoment, RKneeMoment, RAnkleMoment (and L..., or *ViconMoment / *Moment_CGM_*), and
// RHipAngles, RKneeAngles, RAnkleAngles, whose X component is flexion/extension. Converted to this
// project's units and signs (analysis/types.hpp LabResults): the moments from POINT:MOMENT_UNITS
// (Plug-in Gait writes N·mm per kg of body mass), their X signs as the docs' table of real files
// shows them (docs/clinical_c3d.md).
#include <optional>

#include "analysis/types.hpp"
#include "c3d_file.hpp"

namespace og::api {

// nullopt when the file carries none of those points.
std::optional<LabResults> lab_results_from_c3d(const C3dFile& f);

}  // namespace og::api
