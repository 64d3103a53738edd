// StopPoll: asks a stop request (a sink's ShouldStop, a cancelled call) every
// kStride units of work in loops whose single iteration is far cheaper than
// the request (the post-processing of a run: nanoseconds per sample), so that
// a cancel stops them within a bounded amount of work (the "within one step"
// contract, README "The API"). Once it has reported a stop it keeps doing so.
//
// Thread safety: one owner (the thread running the loop); the callback must
// be safe to call from that thread.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

namespace swingplate {

class StopPoll {
 public:
  // Iterations between two calls of `stop`: ~10-50 us of post-processing.
  static constexpr std::uint32_t kStride = 1u << 14;

  explicit StopPoll(std::function<bool()> stop = {}) : stop_(std::move(stop)) {}

  // Counts one iteration; true once a stop was requested.
  bool Tick() {
    if (stopped_ || !stop_ || ++count_ < kStride) return stopped_;
    count_ = 0;
    stopped_ = stop_();
    return stopped_;
  }
  bool stopped() const { return stopped_; }

 private:
  std::function<bool()> stop_;
  std::uint32_t count_ = 0;
  bool stopped_ = false;
};

}  // namespace swingplate
