// ProgressClock: done / total, elapsed and estimated remaining time of a sweep
// or job, as the API's Progress message. The estimate is the mean time per
// point finished so far (since `start`) times the points left.
//
// Thread safety: Make() is const and reads only immutable members.
#pragma once

#include <chrono>
#include <cstdint>

#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

class ProgressClock {
 public:
  // `done_at_start` points were finished, in `elapsed_before_s` seconds, before
  // this clock started (a job resumed after a restart): they count as done and
  // as elapsed time, but not in the rate.
  explicit ProgressClock(uint64_t total, uint64_t done_at_start = 0, double elapsed_before_s = 0)
      : total_(total),
        done_at_start_(done_at_start),
        elapsed_before_s_(elapsed_before_s),
        start_(std::chrono::steady_clock::now()) {}

  v1::Progress Make(uint64_t done) const {
    v1::Progress p;
    p.set_done(done);
    p.set_total(total_);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    p.set_elapsed_s(elapsed_before_s_ + elapsed);
    const uint64_t done_here = done > done_at_start_ ? done - done_at_start_ : 0;
    if (done_here > 0 && done < total_) {
      p.set_estimated_remaining_s(elapsed / static_cast<double>(done_here) *
                                  static_cast<double>(total_ - done));
    }
    return p;
  }
  uint64_t total() const { return total_; }

 private:
  uint64_t total_;
  uint64_t done_at_start_;
  double elapsed_before_s_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace swingplate::service
