// CoarseNow(): a monotonic wall clock cheap enough to read once per solver
// step (CLOCK_MONOTONIC_COARSE: a vDSO read of the kernel's tick, ~5 ns, with
// the tick's resolution of 1-4 ms), for deadlines of tens of milliseconds such
// as a stream's flush interval. steady_clock costs 4-5x more per read.
//
// Thread safety: a pure function.
#pragma once

#include <time.h>

#include <cstdint>

namespace swingplate::service {

inline int64_t CoarseNowNanoseconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC_COARSE, &ts);
  return int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace swingplate::service
