#pragma once
// The analysis: a request in native types to a result in native types. Used by the CLI and the
// server alike, so they cannot drift apart.
#include "types.hpp"

namespace og::api {

AnalysisResult analyze(const AnalysisRequest& request, const AnalysisControl& control = {});

}  // namespace og::api
