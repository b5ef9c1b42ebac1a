#pragma once
// AnalysisResult -> JSON (docs: the response): results written with a unit in every name; also
// the validation's figures, the reference data and the error body.
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/types.hpp"
#include "validation/recordings.hpp"
#include "validation/support_validation.hpp"

namespace og::api {

nlohmann::json to_json(const AnalysisResult& result);
nlohmann::json to_json(const std::vector<ValidationFigure>& figures,
                       const std::vector<SupportFigure>& support);
nlohmann::json error_json(const RequestError& error);
// GET /api/v1/reference: the shipped default gait and Winter's measured moments and GRF.
nlohmann::json reference_json();
// GET /api/v1/formats: the file formats of formats/registry (docs/formats.md), from which the page
// builds its file choices.
nlohmann::json formats_json();

}  // namespace og::api
