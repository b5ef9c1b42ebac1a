#pragma once
// Which processing a request gets (options.processing; docs/clinical_c3d.md, "The lab's
// processing by default"): asked for by name, or, where the request leaves it out (auto), the
// lab's own (plug_in_gait) for a C3D trial that carries the lab's Plug-in Gait moments, at a frame
// rate the preset filters, with its force plates; OrthoGait's own (default) otherwise. A request
// without plates keeps the default: the kinematics-only uncertainty is calibrated at it.
#include <vector>

#include "types.hpp"

namespace og::api {

// The processing the request's options and its files choose, and why.
ProcessingChoice choose_processing(const AnalysisRequest& req);

// auto's choice once the plates met no stance of the stride: nothing is solved bottom-up, so the
// kinematics-only moments get the processing they are calibrated at.
ProcessingChoice no_plate_met_a_stance(const ProcessingChoice& chosen);

// The request with the choice in its options: the processing that runs and its two cut-offs.
AnalysisRequest with_processing(AnalysisRequest req, const ProcessingChoice& choice);

// What the processing that ran says of itself (a request already with_processing): the lab's
// processing reproduces the lab's numbers (processing_reproduces_lab, naming the file's outputs
// where auto chose it), and at frames of twice its cutoff or less it filters nothing
// (processing_unfiltered_at_frame_rate).
std::vector<Warning> processing_warnings(const AnalysisRequest& req);

}  // namespace og::api
