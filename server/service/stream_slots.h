// StreamSlots: the cap on server-streaming calls open at once (Simulate,
// RunSweep, WatchJob; ServiceLimits::max_concurrent_streams, reported in
// ModelInfo.limits). Each open stream holds a queue of at most a few batches
// and, while it computes, a worker: the cap bounds both. A call beyond the
// cap is answered at once with RESOURCE_EXHAUSTED naming the limit.
//
// OpenStream() creates a stream's outlet with the slot attached: released by
// the call's done callback (StreamOutlet's OnDone), exactly once.
//
// Thread safety: StreamSlots is thread-safe (one atomic).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "service/call_log.h"
#include "service/rpc_errors.h"
#include "service/service_environment.h"

namespace swingplate::service {

class StreamSlots {
 public:
  explicit StreamSlots(uint32_t capacity) : capacity_(capacity) {}

  bool TryAcquire() {
    uint32_t open = open_.load(std::memory_order_relaxed);
    do {
      if (open >= capacity_) return false;
    } while (!open_.compare_exchange_weak(open, open + 1, std::memory_order_relaxed));
    return true;
  }
  void Release() { open_.fetch_sub(1, std::memory_order_relaxed); }
  uint32_t open() const { return open_.load(std::memory_order_relaxed); }
  uint32_t capacity() const { return capacity_; }

 private:
  const uint32_t capacity_;
  std::atomic<uint32_t> open_{0};
};

template <typename Outlet>
struct OpenedStream {
  typename Outlet::Endpoints ends;
  bool admitted;  // false: the stream is already closed with RESOURCE_EXHAUSTED
};

// The outlet of a new stream whose call is logged by `record`; without a
// free slot in env.streams it is closed at once (return ends.reactor).
template <typename Outlet>
OpenedStream<Outlet> OpenStream(const ServiceEnvironment& env, std::shared_ptr<CallRecord> record) {
  StreamSlots* slots = env.streams;
  const bool admitted = slots == nullptr || slots->TryAcquire();
  typename Outlet::Endpoints ends =
      Outlet::Create(env.stream_queue_messages, env.writer,
                     [record = std::move(record), slots, admitted](const grpc::Status& s) {
                       record->Done(s);
                       if (admitted && slots != nullptr) slots->Release();
                     });
  if (!admitted) {
    ends.outlet->Close(ResourceExhausted(
        "max_concurrent_streams", "the server has " + std::to_string(slots->capacity()) +
                                      " streams open (Simulate, RunSweep, WatchJob); retry later"));
  }
  return {ends, admitted};
}

}  // namespace swingplate::service
