// ColumnBatch: accumulates samples of selected channels and packs them into a
// SampleBatch's `data` as service.proto specifies: count * channels
// little-endian IEEE-754 doubles, channel-major (column c occupies bytes
// [8*c*count, 8*(c+1)*count)). Storage is allocated once (capacity samples);
// appending never allocates. Capacity 0 means "grow as needed" (whole-run
// histories of sweep points).
//
// Thread safety: none; one owner at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/channels.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

class ColumnBatch {
 public:
  ColumnBatch(std::vector<int> channels, uint32_t capacity);

  void Append(const SampleValues& sample);
  uint32_t count() const { return count_; }
  bool full() const { return capacity_ > 0 && count_ == capacity_; }
  size_t channel_count() const { return channels_.size(); }
  // Bytes `data` will take for the current count.
  uint64_t data_bytes() const { return uint64_t{count_} * channels_.size() * sizeof(double); }

  // Writes count and data (first_sample and sequence are the caller's).
  // `stride` keeps every stride-th stored sample (further decimation).
  void PackInto(v1::SampleBatch* batch, uint32_t stride = 1) const;
  void Clear();

 private:
  std::vector<int> channels_;
  uint32_t capacity_;
  uint32_t count_ = 0;
  std::vector<std::vector<double>> columns_;
};

}  // namespace swingplate::service
