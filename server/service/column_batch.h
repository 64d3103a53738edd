// Columnar sample packing for SampleBatch.data as service.proto specifies:
// count * channels little-endian IEEE-754 doubles, channel-major (column c
// occupies bytes [8*c*count, 8*(c+1)*count)).
//
// ColumnBatch (streaming) collects samples row by row (one contiguous copy
// per sample on the solver's thread) and hands them over still row-major;
// ToWireLayout() transposes a batch into the wire format just before it is
// written, on the thread that writes it. Why: the column-major scatter (one
// store per channel into as many cache lines) cost the solver thread ~4 % of
// a full-resolution run; the transposition is the same work, done off it.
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

  // Sets batch->count and batch->data, the data still row-major (count rows
  // of channels doubles): ToWireLayout() must run before it is sent. Leaves
  // this batch empty. first_sample and sequence are the caller's.
  void MoveInto(v1::SampleBatch* batch);

 private:
  std::vector<int> channels_;
  bool all_channels_;  // channels_ is 0, 1, ..., kNumChannels - 1: one memcpy per sample
  uint32_t capacity_;
  uint32_t count_ = 0;
  std::vector<double> rows_;  // capacity_ rows of channels_.size() values, reused
};

// Transposes the row-major data MoveInto() left in `batch` (count rows of
// `channels` values) into the wire format: count * channels little-endian
// doubles, channel-major.
void ToWireLayout(v1::SampleBatch* batch, size_t channels);

// Moves the wire-format data of `batch` into batch->columns, one
// ChannelValues per name of `channels` (HistoryOptions.layout =
// SAMPLE_LAYOUT_COLUMNS); data is left empty.
void ToChannelValues(v1::SampleBatch* batch, const std::vector<v1::ChannelDescriptor>& channels);

// Packs every `stride`-th value of equally long columns into `batch`.
void PackColumns(const std::vector<std::vector<double>>& columns, uint32_t stride,
                 v1::SampleBatch* batch);

}  // namespace swingplate::service
