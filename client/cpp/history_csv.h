// History CSV: writes a streamed time history (StreamHeader + SampleBatch
// messages) as CSV, one row per sample, one column per channel (header row:
// "name [unit]", as the local swingplate-solve writes it), values in shortest
// round-trip form. SampleBatch data is
// columnar little-endian doubles (service.proto).
//
// Thread safety: not thread-safe; one writer per output file.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

// Batch -> values[channel][sample]; an error if the size does not match.
CliResult<std::vector<std::vector<double>>> DecodeBatch(const v1::SampleBatch& batch, int channels);

class HistoryCsvWriter {
 public:
  explicit HistoryCsvWriter(std::ostream& out) : out_(out) {}
  void WriteHeader(const v1::StreamHeader& header);
  CliStatus WriteBatch(const v1::SampleBatch& batch);
  uint64_t rows() const { return rows_; }

 private:
  std::ostream& out_;
  int channels_ = 0;
  uint64_t rows_ = 0;
};

}  // namespace swingplate::cli
