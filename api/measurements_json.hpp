#pragma once
// The request's subject.measurements_m: the subject's measurements a clinical marker set's joint
// centres take (Plug-in Gait's subject parameters), which a C3D carries in PROCESSING and a .trc
// cannot carry. Each in m; the sided ones (leg_length, knee_width, ankle_width, asis_trochanter)
// one number for both legs or {"right": m, "left": m}. Every fault names its field.
#include <nlohmann/json.hpp>

#include "formats/clinical_landmarks.hpp"

namespace og::api {

// subject's measurements_m (subject: the request's "subject", any JSON; none: all absent).
SubjectMeasurements parse_measurements(const nlohmann::json& subject);

}  // namespace og::api
