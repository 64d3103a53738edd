// What every JobStore does the same way with its rows, whatever the engine:
// parsing a stored job, the DATA_LOSS of a record that does not parse (for
// its own job only, job_store.h), listing such a job from its columns, and
// ListJobs' page token (the last listed job's creation sequence number).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "service/job_store.h"

namespace swingplate::service {

// DATA_LOSS naming the job and what of it does not parse ("record",
// "request", "result of point 3").
Status DamagedRow(std::string_view what, std::string_view job_id);
Status DamagedResult(std::string_view job_id, int64_t point_index);

// A job from its stored columns; DATA_LOSS when a message does not parse.
Result<StoredJob> ParseStoredJob(std::string_view job_id, const std::string& job_bytes,
                                 const std::string& request_bytes, std::string owner);

// How ListJobs shows a job whose record does not parse: from its columns,
// with what is wrong as its error.
v1::Job ListedFromColumns(std::string job_id, std::string request_id, int64_t state,
                          const Status& problem);

// The sequence number after which a ListJobs page starts (0 for "").
Result<int64_t> ParsePageToken(std::string_view page_token);

// Retention's order: the earliest finished first (stable).
void SortByFinish(std::vector<FinishedJobInfo>* jobs);

}  // namespace swingplate::service
