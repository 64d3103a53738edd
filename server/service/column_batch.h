// Columnar sample packing for SampleBatch.data as service.proto specifies:
// count * channels little-endian IEEE-754 doubles, channel-major (column c
// occupies bytes [8*c*count, 8*(c+1)*count)).
//
// ColumnBatch (streaming) writes each sample straight into a buffer laid out
// as the wire format for `capacity` samples, so a full batch moves into its
// message without a copy (a partial last batch is compacted in place).
// PackColumns packs whole-run histories held as per-channel vectors.
//
// Thread safety: none; one owner at a time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/channels.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

class ColumnBatch {
 public:
  ColumnBatch(std::vector<int> channels, uint32_t capacity);

  void Append(const SampleValues& sample);
  uint32_t count() const { return count_; }
  bool full() const { return count_ == capacity_; }
  void Clear() { count_ = 0; }

  // Sets batch->count and batch->data (first_sample and sequence are the
  // caller's) and leaves this batch empty.
  void MoveInto(v1::SampleBatch* batch);

 private:
  std::vector<int> channels_;
  uint32_t capacity_;
  uint32_t count_ = 0;
  std::string wire_;  // column c at doubles [c * capacity_, c * capacity_ + count_)
};

// Packs every `stride`-th value of equally long columns into `batch`.
void PackColumns(const std::vector<std::vector<double>>& columns, uint32_t stride,
                 v1::SampleBatch* batch);

}  // namespace swingplate::service
