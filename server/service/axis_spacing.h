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
// start); j = count - 1 gives stop exactly.
// Linear: the double nearest to the exact rational
// start + j (stop - start) / (count - 1) (ties to even), computed exactly
// with error-free transformations (no FMA contraction, no -march dependence;
// beyond magnitudes of 2^960 after an exact scaling by 2^-128).
// Log (start, stop > 0): start (stop / start)^f with f = j / (count - 1), each
// operation rounded on its own (std::pow of the C library).
double LinearSpacingValue(double start, double stop, uint64_t count, uint64_t j);
double LogSpacingValue(double start, double stop, uint64_t count, uint64_t j);

}  // namespace swingplate::service
