#pragma once
// The analysis as one CSV a spreadsheet opens: '#' lines with the subject, the options and the
// recommended stiffness K with its interval under the moments' uncertainty, then one row per
// sample of the per-sample series (moments, GRF per foot, joint angles).
#include <string>

#include "analysis/types.hpp"

namespace og::api {

std::string result_csv(const AnalysisResult& r);

}  // namespace og::api
