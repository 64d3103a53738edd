// Stream gauges: process-wide counts of what the streaming calls hold in
// memory (messages queued in StreamOutlets and their bytes, outlets alive), so tests and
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
  // StreamOutlets alive: back to its former value once the streams have
  // ended, whatever way they ended (a leak test checks it).
  static inline std::atomic<int64_t> live_outlets{0};
};

}  // namespace swingplate::service
