#include "job_state.hpp"

#include <array>

namespace og::server {
namespace {

constexpr std::array<const char*, 5> kNames = {"queued", "running", "done", "failed", "cancelled"};

}  // namespace

const char* job_state_name(JobState s) { return kNames.at(static_cast<std::size_t>(s)); }

std::optional<JobState> job_state_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<JobState>(i);
  return std::nullopt;
}

nlohmann::json job_status_json(const JobSnapshot& job) {
  nlohmann::json j = {{"id", job.id},
                      {"status", job_state_name(job.state)},
                      {"progress", job.progress},
                      {"cost_so_far", job.cost_so_far},
                      // Deprecated alias of cost_so_far, kept for existing clients: never a best.
                      {"best_cost", job.cost_so_far}};
  if (job.state == JobState::kDone) j["result"] = job.result;
  if (job.state == JobState::kFailed) j["error"] = job.error;
  if (job.expires_in_s) j["expires_in_s"] = *job.expires_in_s;
  return j;
}

}  // namespace og::server
