// HistoryLayout: which channels a time history carries (column order) and how
// it is decimated, parsed from the API's HistoryOptions.
//
// Decimation rule (Simulate, sweep and job histories alike): samples with
// undecimated index i = 0, k, 2k, ... are kept, i.e. decimated sample d is step
// d*k. With max_samples = M > 0 and a run of T samples, k is raised to the
// smallest value that keeps at most M samples: k = max(decimation,
// floor((T-1)/M) + 1).
//
// Thread safety: plain values and stateless functions.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "service/rpc_errors.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

struct HistoryLayout {
  std::vector<int> channels;    // solver Channel indices in column order
  uint32_t decimation = 1;      // requested k (>= 1)
  uint64_t max_samples = 0;     // 0: no maximum
  bool channel_values = false;  // SAMPLE_LAYOUT_COLUMNS: SampleBatch.columns, not data

  std::vector<v1::ChannelDescriptor> Descriptors() const;
};

// Empty `channels` selects all. Unknown or repeated names are reported as
// "<prefix>.channels[i]".
HistoryLayout ParseHistoryOptions(const v1::HistoryOptions& options, std::string_view prefix,
                                  Violations* violations);

// True when a sweep/job request asks for per-point histories.
bool WantsHistory(const v1::HistoryOptions& options);

// The effective k for a run of `total_samples` samples (rule above).
uint32_t EffectiveDecimation(uint64_t total_samples, uint32_t decimation, uint64_t max_samples);

// Samples kept from a run of `total_samples` samples at decimation k.
uint64_t DecimatedCount(uint64_t total_samples, uint32_t decimation);

}  // namespace swingplate::service
