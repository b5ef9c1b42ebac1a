#pragma once
// What a job is at one moment, whichever store holds it, and the one JSON form of it that
// GET /api/v1/jobs/{id} answers: both stores build the same answer from this.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace og::server {

enum class JobState { kQueued, kRunning, kDone, kFailed, kCancelled };

const char* job_state_name(JobState s);
std::optional<JobState> job_state_from_name(const std::string& name);
inline bool job_finished(JobState s) { return s >= JobState::kDone; }

struct JobSnapshot {
  std::string id;
  JobState state = JobState::kQueued;
  double progress = 0;
  // The fit's per-sample problems are independent: this is the sum of the costs of the samples
  // solved so far, so it rises to the fit's total cost; it is no best of anything.
  double cost_so_far = 0;
  nlohmann::json result, error;      // result when done, error when failed
  std::optional<long> expires_in_s;  // finished jobs only
};

nlohmann::json job_status_json(const JobSnapshot& job);

}  // namespace og::server
