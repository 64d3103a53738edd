// What a chart can show: the gateway thins a Simulate stream to at most
// `max_points` samples (plus the last one) before it reaches the browser.
//
// The rule (docs/dashboard.md, "Decimation"): sample i of the server's
// sequence is sent when i is a multiple of the stride k, where k is the
// smallest power of two with floor(i / k) + 1 <= max_points. k only grows,
// by doublings, while the stream runs; each doubling is announced, and the
// page then drops the samples it holds whose index is not a multiple of the
// new k, which leaves exactly the samples the gateway would have sent with
// that k from the start. The stream's last sample is always sent (at the
// end), so a chart ends where the run ended. Exact samples, no averaging:
// what the page reads back is a value the server computed.
// max_points = 0 sends every sample (full resolution).
//
// Thread safety: none; one instance per stream, used by one thread.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace swingplate::dashboard {

// The samples of one server batch that are sent on.
struct Selection {
  std::vector<uint64_t> indices;             // in the server's (decimated) sequence
  std::vector<std::vector<double>> columns;  // per channel, the values at `indices`
  uint64_t stride = 1;                       // k after this batch
  bool stride_changed = false;               // k grew during this batch
};

class StrideDecimator {
 public:
  StrideDecimator(uint64_t max_points, size_t channels);

  // One batch: `count` samples from index `first`, channel-major doubles
  // (`columns` x `count`, little-endian as on the wire, already decoded).
  Selection Take(uint64_t first, uint32_t count, const std::vector<const double*>& columns);

  // The stream's last sample when Take() did not send it; empty otherwise.
  // Call once, after the last batch.
  Selection Tail();

  uint64_t stride() const { return stride_; }

 private:
  uint64_t max_points_;
  uint64_t stride_ = 1;
  bool last_sent_ = true;
  uint64_t last_index_ = 0;
  std::vector<double> last_values_;
};

}  // namespace swingplate::dashboard
