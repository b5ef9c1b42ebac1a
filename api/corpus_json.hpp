#pragma once
// `orthogait validate`'s "corpus" object: the validation corpus's per-leg figures and the
// leave-one-lab-out check of the stated moment uncertainty (validation/corpus_report.hpp,
// validation/table_derivation.hpp), for the foot7 model the analysis defaults to.
#include <nlohmann/json.hpp>

namespace og::api {

nlohmann::json corpus_json();

}  // namespace og::api
