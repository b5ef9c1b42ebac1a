#pragma once
// A short human summary of an analysis (`orthogait summary` prints it).
#include <string>

#include "types.hpp"

namespace og::api {

std::string human_summary(const AnalysisResult& result);

}  // namespace og::api
