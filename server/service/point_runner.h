// Point runner: one sweep or job point, from its plan index to a PointResult
// (index, axis values, summary and, when asked for, its whole decimated
// history in one columnar SampleBatch).
//
// Histories: the selected channels are recorded in memory during the run
// (every step when max_samples is set, since the effective decimation depends
// on the run's length; otherwise every k-th) and decimated afterwards by the
// rule of history_layout.h. A run too long to record (more than
// kMaxRecordedValues doubles) is run again at the effective decimation.
//
// Thread safety: RunPoint() is reentrant; concurrent calls for different
// points share only the const plan and options.
#pragma once

#include <grpcpp/support/status.h>

#include <atomic>
#include <cstdint>

#include "service/history_layout.h"
#include "service/service_limits.h"
#include "service/sweep_plan.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

struct PointOptions {
  bool history = false;
  HistoryLayout layout;  // when history
  ServiceLimits limits;
};

inline constexpr uint64_t kMaxRecordedValues = uint64_t{1} << 21;  // 16 MiB of doubles
// Bytes a PointResult needs besides its history data (summary, parameters).
inline constexpr uint64_t kPointOverheadBytes = 16 << 10;

// Checks what can be checked before any point runs (the history of one point
// must fit in a message when max_samples bounds it).
grpc::Status CheckPointOptions(const PointOptions& options);

// Runs point `index` of `plan`. Fails (RESOURCE_EXHAUSTED max_message_bytes)
// only when the point's history would not fit in one message. A stopped run is
// returned with RUN_STATUS_CANCELLED.
grpc::Status RunPoint(const SweepPlan& plan, uint64_t index, const PointOptions& options,
                      const std::atomic<bool>* stop, v1::PointResult* result);

}  // namespace swingplate::service
