#include "service/job_rows.h"

#include <algorithm>
#include <charconv>
#include <utility>

namespace swingplate::service {

Status DamagedRow(std::string_view what, std::string_view job_id) {
  return Status::DataLoss("job database: the stored " + std::string(what) + " of job " +
                          std::string(job_id) +
                          " is damaged (it does not parse); other jobs are not affected");
}

Status DamagedResult(std::string_view job_id, int64_t point_index) {
  return DamagedRow("result of point " + std::to_string(point_index), job_id);
}

Result<StoredJob> ParseStoredJob(std::string_view job_id, const std::string& job_bytes,
                                 const std::string& request_bytes, std::string owner) {
  StoredJob out;
  out.owner = std::move(owner);
  if (!out.job.ParseFromString(job_bytes)) return DamagedRow("record", job_id);
  if (!out.request.ParseFromString(request_bytes)) return DamagedRow("request", job_id);
  return out;
}

v1::Job ListedFromColumns(std::string job_id, std::string request_id, int64_t state,
                          const Status& problem) {
  v1::Job listed;
  listed.set_job_id(std::move(job_id));
  listed.set_request_id(std::move(request_id));
  listed.set_state(v1::JobState_IsValid(static_cast<int>(state)) ? static_cast<v1::JobState>(state)
                                                                 : v1::JOB_STATE_UNSPECIFIED);
  listed.set_error(problem.message());
  return listed;
}

Result<int64_t> ParsePageToken(std::string_view page_token) {
  int64_t after = 0;
  if (page_token.empty()) return after;
  auto [ptr, ec] = std::from_chars(page_token.data(), page_token.data() + page_token.size(), after);
  if (ec != std::errc() || ptr != page_token.data() + page_token.size() || after < 0) {
    return Status::InvalidArgument("page_token", "is not a token returned by ListJobs");
  }
  return after;
}

void SortByFinish(std::vector<FinishedJobInfo>* jobs) {
  std::stable_sort(jobs->begin(), jobs->end(),
                   [](const FinishedJobInfo& a, const FinishedJobInfo& b) {
                     return a.finished_unix_s < b.finished_unix_s;
                   });
}

}  // namespace swingplate::service
