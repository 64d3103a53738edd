#include "decimator.h"

namespace swingplate::dashboard {

StrideDecimator::StrideDecimator(uint64_t max_points, size_t channels)
    : max_points_(max_points), last_values_(channels) {}

Selection StrideDecimator::Take(uint64_t first, uint32_t count,
                                const std::vector<const double*>& columns) {
  Selection out;
  out.columns.resize(columns.size());
  for (uint32_t j = 0; j < count; ++j) {
    const uint64_t i = first + j;
    if (max_points_ > 0) {
      while (i / stride_ + 1 > max_points_) {
        stride_ *= 2;
        out.stride_changed = true;
      }
    }
    last_sent_ = i % stride_ == 0;
    if (last_sent_) {
      out.indices.push_back(i);
      for (size_t c = 0; c < columns.size(); ++c) out.columns[c].push_back(columns[c][j]);
    }
  }
  if (count > 0 && !last_sent_) {
    last_index_ = first + count - 1;
    for (size_t c = 0; c < columns.size(); ++c) last_values_[c] = columns[c][count - 1];
  }
  // A sent sample was appended and the stride may have grown past earlier
  // ones in this batch: keep only multiples of the final stride.
  if (out.stride_changed) {
    size_t kept = 0;
    for (size_t n = 0; n < out.indices.size(); ++n) {
      if (out.indices[n] % stride_ != 0) continue;
      out.indices[kept] = out.indices[n];
      for (auto& column : out.columns) column[kept] = column[n];
      ++kept;
    }
    out.indices.resize(kept);
    for (auto& column : out.columns) column.resize(kept);
  }
  out.stride = stride_;
  return out;
}

Selection StrideDecimator::Tail() {
  Selection out;
  out.stride = stride_;
  out.columns.resize(last_values_.size());
  if (last_sent_) return out;
  out.indices.push_back(last_index_);
  for (size_t c = 0; c < last_values_.size(); ++c) out.columns[c].push_back(last_values_[c]);
  last_sent_ = true;
  return out;
}

}  // namespace swingplate::dashboard
