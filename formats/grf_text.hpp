#pragma once
// OpenSim external-loads files (.mot/.sto) sent as the request's "grf.text": one or more force
// plates in the file's global frame, read into PlateSeries. Every error is a RequestError on
// "grf.text" naming the line and, for a cell, the column.
#include <string_view>

#include "analysis/types.hpp"

namespace og::api {

// Header lines up to "endheader", a row of labels, then one row per sample. A plate is a set of
// columns <stem>_vx, <stem>_vy, <stem>_px, <stem>_py whose stem contains "ground_force"
// (ground_force_*, 1_ground_force_*, 2_ground_force_*, l_ground_force_*, r_ground_force_*, ...):
// the force on the body (N) and its point of application (m), x forward, y up. The out-of-plane
// _vz and _pz, the ground_torque_* columns and any others are ignored and listed. Needs a time
// column and at least one plate; the plates' names are their stems. plate_to_foot stays empty.
PlateGrfInput parse_grf_mot(std::string_view text);

}  // namespace og::api
