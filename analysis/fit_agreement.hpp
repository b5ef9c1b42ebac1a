#pragma once
// Whether the fit identified the moments it reports. Over each sample's short interval the
// tracking hardly depends on the moments, so a global search can track the gait closely with
// moments far from inverse dynamics. Where the fitted moments differ from the analysis's inverse
// dynamics by more than the moments' own validated uncertainty, the response says so.
#include <vector>

#include "core/inverse_dynamics.hpp"
#include "types.hpp"

namespace og::api {

// r: an analysis with its fit, its inverse dynamics and its per-sample uncertainty. Legs solved
// bottom-up from a measured plate are compared too: the fit carries their plates
// (core/root_loads.hpp).
std::vector<Warning> check_fit_agreement(const AnalysisResult& r);

// Per joint and leg phase (moment_uncertainty.hpp's leg_phase), whether the fit's tracking
// determined the moments: the smallest moment change the tracking can tell apart (the fit's own
// forward-check error over the tracking's sensitivity to that joint's moment over one sample
// interval, core/fit_sensitivity.hpp) against the moments' validated uncertainty; and where the
// fitted moments differ from inverse dynamics by more than that uncertainty. samples: the
// kinematics at r.time_s; id: the analysis's inverse dynamics there (its chain per sample).
// Empty without a fit.
std::vector<FitIdentification> fit_identification(const AnalysisResult& r, const Model& model,
                                                  const std::vector<KinematicSample>& samples,
                                                  const std::vector<InverseDynamicsSample>& id);

}  // namespace og::api
