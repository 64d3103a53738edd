// StopSink: a SampleSink that only answers ShouldStop() from a shared flag, for
// runs whose samples nobody wants (Evaluate, sweep points without history). It
// is how a cancelled call or an expired deadline stops a solve within one step.
//
// Thread safety: the flag may be set from any thread; the sink itself is used
// by the one thread running Simulate().
#pragma once

#include <atomic>

#include "solver/simulation.h"

namespace swingplate::service {

class StopSink : public SampleSink {
 public:
  explicit StopSink(const std::atomic<bool>* stop) : stop_(stop) {}
  void OnSample(long /*index*/, const SampleValues& /*sample*/) override { ++samples_; }
  bool ShouldStop() override { return stop_->load(std::memory_order_relaxed); }
  bool NeedsLinkAngles() const override { return false; }
  long samples() const { return samples_; }

 private:
  const std::atomic<bool>* stop_;
  long samples_ = 0;
};

}  // namespace swingplate::service
