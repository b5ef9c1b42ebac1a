#pragma once
// Whether the fit identified the moments it reports. Over each sample's short interval the
// tracking hardly depends on the moments, so a global search can track the gait closely with
// moments far from inverse dynamics. Where the fitted moments differ from the analysis's inverse
// dynamics by more than the moments' own validated uncertainty, the response says so.
#include <vector>

#include "types.hpp"

namespace og::api {

// r: an analysis with its fit, its inverse dynamics and its per-sample uncertainty. Legs solved
// bottom-up from a measured plate are left out: the fit's top-down chain cannot see their residual.
std::vector<Warning> check_fit_agreement(const AnalysisResult& r);

}  // namespace og::api
