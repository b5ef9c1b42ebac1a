#include "job_runner.hpp"

#include "api/json_mapping.hpp"
#include "api/pipeline.hpp"

namespace og::server {

JobOutcome run_job(const api::AnalysisRequest& request, const JobLimits& limits,
                   const std::atomic<bool>& cancel,
                   const std::function<void(double, double)>& progress) {
  api::AnalysisControl control = limits.control;
  control.cancel = &cancel;
  control.deadline = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(limits.deadline_s));
  control.progress = progress;
  JobOutcome out;
  try {
    out.result = api::to_json(api::analyze(request, control));
  } catch (const FitCancelled&) {
    out.state = JobState::kCancelled;
  } catch (const api::RequestError& e) {
    out.state = JobState::kFailed;
    out.error = api::error_json(e)["error"];
  } catch (const std::exception&) {
    out.state = JobState::kFailed;
    out.error = {{"code", "internal_error"}, {"message", "the analysis failed"}, {"field", ""}};
  }
  return out;
}

}  // namespace og::server
