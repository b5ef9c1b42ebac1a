#pragma once
// The lab's own results a file carries (LabResults: its model's moments and angles on the
// recording's clock) put on the response's samples beside ours, with the RMS difference per
// joint (types.hpp LabReferenceOut).
#include "types.hpp"

namespace og::api {

// stride_start_s: the analysed stride's right heel strike on the recording's clock (the response's
// time_s counts from it).
LabReferenceOut lab_reference(const LabResults& lab, double stride_start_s,
                              const AnalysisResult& r);

}  // namespace og::api
