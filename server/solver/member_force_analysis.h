// MemberForceAnalysis of a member force history over the first semicycle
// (docs/model.md reading 4).
//
// The force first oscillates (the members' 700-900 rad/s modes excited at
// t = 0), then, with enough damping, rises without oscillating to a maximum
// and falls to the end of the semicycle. Scanning back from the end: the
// monotone fall, the maximum, the monotone rise, and the local minimum where
// the rise starts = the end of the initial oscillatory interval. If that
// smooth tail covers less than a quarter of the interval, the force is taken
// to oscillate throughout, and the mid-line (mean) and half-width (amplitude)
// of the envelopes through its local maxima and minima are reported instead.
//
// Thread safety: pure function.
#pragma once

#include <span>

#include "solver/stop_poll.h"
#include "solver/summary.h"

namespace swingplate {

// `end` is the number of leading samples before the terminal friction-sign
// flip (end <= values.size()); all spans have the same length. With `stop`,
// each loop asks it every StopPoll::kStride samples; once it reports a stop
// the analysis returns at once, incomplete (the caller sees stop->stopped()).
MemberForceAnalysis AnalyzeMemberForce(std::span<const double> time, std::span<const double> phi1,
                                       std::span<const double> values, size_t end,
                                       StopPoll* stop = nullptr);

}  // namespace swingplate
