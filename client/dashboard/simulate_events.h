// The event stream of one Simulate call as the page reads it:
//   header   {"header": StreamHeader, "max_points": P, "stride": 1}
//   samples  {"i": [sample indices], "stride": k, "stride_changed": bool,
//             "columns": [[values of channel 0], [channel 1], ...]}   (header order)
//   event    Event                      (semicycle ends, friction sign changes, ...)
//   summary  Summary
//   end      {"code": "OK"}   or   error {"error": {...}} (json_api.h)
// decimated by StrideDecimator (decimator.h). Numbers are the shortest text
// that reads back as the same double; NaN and infinities become null.
//
// Thread safety: none; one instance per stream.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "decimator.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::dashboard {

class SimulateEvents {
 public:
  explicit SimulateEvents(uint64_t max_points) : max_points_(max_points) {}

  // SSE text for one message of the call.
  std::string OnMessage(const swingplate::v1::SimulateResponse& message);

 private:
  std::string OnBatch(const swingplate::v1::SampleBatch& batch);
  std::string SamplesEvent(const Selection& selection) const;

  uint64_t max_points_;
  size_t channels_ = 0;
  std::optional<StrideDecimator> decimator_;
};

// Appends `value` as JSON (shortest round-trip; null for NaN/inf).
void AppendJsonNumber(std::string* out, double value);

}  // namespace swingplate::dashboard
