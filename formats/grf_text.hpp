#pragma once
// OpenSim external-loads files (.mot/.sto) sent as the request's "grf.text": one or more force
// plates in the file's global frame, read into PlateSeries. Every error is a RequestError on
// "grf.text" naming the line and, for a cell, the column.
#include <string_view>

#include "analysis/types.hpp"

namespace og::api {

// Header lines up to "endheader", a row of labels, then one row per sample. A plate is a set of
// columns <stem>_vx, <stem>_vy, <stem>_px, <stem>_py whose stem names a force (ground_force,
// 1_ground_force, l_ground_force, ground_force_r, r.gr_force, calcn_r_force, ...): the force on
// the body (N) and its point of application (m), x forward, y up. The plate's torque about z
// (<stem with force turned into torque>_z, e.g. ground_torque_z), where the file has it, is folded
// into the point (x moved by Tz/fy), as OpenSim's ID applies it with the force. The out-of-plane
// _vz and _pz, the other torques and any other columns are ignored and listed. Needs a time
// column and at least one plate; the plates' names are their stems. plate_to_foot stays empty.
PlateGrfInput parse_grf_mot(std::string_view text);

}  // namespace og::api
