#pragma once
// A C3D trial's own gait events: the EVENT group the lab's software writes (EVENT:CONTEXTS
// "Right"/"Left", EVENT:LABELS "Foot Strike"/"Foot Off", EVENT:TIMES as minutes and seconds
// pairs, on the trial's clock: frame n at (n - 1) / POINT:RATE); also the side in the label
// under any context ("RHS", "LTO", "Right Foot Strike", "L Toe Off") and "Heel Strike",
// "Initial Contact", "Toe Off" for the two kinds. Other events (General without a side, or
// other labels) are not gait events and are passed over.
#include <optional>
#include <string>
#include <vector>

#include "analysis/types.hpp"
#include "c3d_file.hpp"

namespace og::api {

// nullopt when the file has no usable foot events.
std::optional<FileEvents> events_from_c3d(const C3dFile& f);

// The file's events where they hold a complete stride (core/gait_events' complete_strides), right
// or left, within the trial's frames (time_s, the trial's clock); nullopt, with the warning
// `file_events_incomplete` naming what they hold, where they do not: labs often mark only the
// strikes on the plates (biomechZoo's sample study: one right and one left Foot Strike), and the
// stride's events are then detected from the kinematics as for a file without events.
std::optional<FileEvents> usable_file_events(std::optional<FileEvents> events,
                                             const std::vector<double>& time_s,
                                             std::vector<Warning>& warnings,
                                             const std::string& field);

}  // namespace og::api
