#pragma once
// The analysis: a request in native types to a result in native types. Used by the CLI and the
// server alike, so they cannot drift apart.
#include "types.hpp"

namespace og::api {

AnalysisResult analyze(const AnalysisRequest& request, const AnalysisControl& control = {});

// Why a recording may be shorter than its file: the reader's frames_left_out warning (a gap on a
// landmark cut it), as a sentence to end an error about a stride it does not hold; empty when
// every frame was kept.
std::string frames_left_out_note(const KinematicsInput& k);

// Where the reader set a file's own events aside (its file_events_incomplete warning), a sentence
// saying so to end an error about the detected stride; empty otherwise.
std::string events_set_aside_note(const KinematicsInput& k);

}  // namespace og::api
