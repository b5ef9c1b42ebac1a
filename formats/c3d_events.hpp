#pragma once
// A C3D trial's own gait events: the EVENT group the lab's software writes (EVENT:CONTEXTS
// "Right"/"Left", EVENT:LABELS "Foot Strike"/"Foot Off", EVENT:TIMES as minutes and seconds
// pairs, on the trial's clock: frame n at (n - 1) / POINT:RATE). Other events (General, or
// labels other than those two) are not gait events and are passed over.
#include <optional>

#include "analysis/types.hpp"
#include "c3d_file.hpp"

namespace og::api {

// nullopt when the file has no usable foot events.
std::optional<FileEvents> events_from_c3d(const C3dFile& f);

}  // namespace og::api
