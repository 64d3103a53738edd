// Axis spacing: the value of point j of a linearly or logarithmically spaced
// sweep axis, computed from (start, stop, count, j) alone, so that no axis is
// ever materialised and every caller (the whole sweep, a point-index range of
// it, a job resumed after a restart) gets the same double for the same j.
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>

namespace swingplate::service {

// Point j (0 <= j < count) of start..stop (inclusive), count >= 1 (count 1:
// start). Linear: start + j (stop - start) / (count - 1). Log (start, stop > 0):
// start (stop / start)^(j / (count - 1)). j = count - 1 gives stop exactly.
double LinearSpacingValue(double start, double stop, uint64_t count, uint64_t j);
double LogSpacingValue(double start, double stop, uint64_t count, uint64_t j);

}  // namespace swingplate::service
