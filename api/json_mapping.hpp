#pragma once
// The one JSON mapping of the API (README, API): requests are checked field by field and turned
// into native types here, and results are written with a unit in every name.
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/default_gait.hpp"
#include "analysis/types.hpp"
#include "validation/recordings.hpp"
#include "validation/support_validation.hpp"

namespace og::api {

// Throws RequestError naming the offending field (unknown fields are errors too).
AnalysisRequest parse_request(const nlohmann::json& body);
nlohmann::json to_json(const AnalysisResult& result);
nlohmann::json to_json(const std::vector<ValidationFigure>& figures,
                       const std::vector<SupportFigure>& support);
nlohmann::json error_json(const RequestError& error);
// GET /api/v1/reference: the shipped default gait and Winter's measured moments and GRF.
nlohmann::json reference_json();

}  // namespace og::api
