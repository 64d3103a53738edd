// Stream gauges: process-wide counts of what the streaming calls hold in
// memory (messages queued in StreamOutlets and their bytes), so tests and
// benchmarks can check that a stalled reader does not make the server buffer
// without bound.
//
// Thread safety: atomics; updated by every StreamOutlet.
#pragma once

#include <atomic>
#include <cstdint>

namespace swingplate::service {

struct StreamGauges {
  static inline std::atomic<int64_t> queued_messages{0};
  static inline std::atomic<int64_t> queued_bytes{0};
  static inline std::atomic<int64_t> parks{0};  // producers parked so far
};

}  // namespace swingplate::service
