// libFuzzer: the whole analysis entry point, with small budgets (21 samples, a short fit, a
// coarse stiffness grid) so each input runs in milliseconds. A RequestError (400/422) is the
// only allowed way to refuse an input; a result must be finite (the pipeline checks it).
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto body = nlohmann::json::parse(data, data + size, nullptr, false);
  if (body.is_discarded()) return 0;
  try {
    og::api::AnalysisRequest req = og::api::parse_request(body);
    req.options.samples = 21;
    // The fit only when the input asks for one: instrumented fits take seconds each.
    if (!body.contains("options") || !body["options"].is_object() ||
        !body["options"].contains("fit"))
      req.options.fit.method = og::FitMethod::kNone;
    req.options.fit.max_evaluations = std::min<long>(req.options.fit.max_evaluations, 100);
    req.options.stiffness.points = std::min(req.options.stiffness.points, 21);
    req.options.refit_points = std::min(req.options.refit_points, 2);
    og::api::analyze(req);
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
