#include "service/column_batch.h"

#include <bit>
#include <cstring>
#include <string>
#include <utility>

namespace swingplate::service {
namespace {

// The wire format is little-endian; on a big-endian host each double is
// byte-reversed.
void StoreLittleEndian(const double* values, size_t n, char* out) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out, values, n * sizeof(double));
  } else {
    for (size_t i = 0; i < n; ++i) {
      uint64_t bits;
      std::memcpy(&bits, &values[i], sizeof bits);
      for (int b = 0; b < 8; ++b) out[i * 8 + static_cast<size_t>(b)] = static_cast<char>(bits >> (8 * b));
    }
  }
}

}  // namespace

ColumnBatch::ColumnBatch(std::vector<int> channels, uint32_t capacity)
    : channels_(std::move(channels)), capacity_(capacity), columns_(channels_.size()) {
  for (auto& column : columns_) column.resize(capacity_);
}

void ColumnBatch::Append(const SampleValues& sample) {
  if (capacity_ == 0) {
    for (size_t c = 0; c < channels_.size(); ++c) {
      columns_[c].push_back(sample[static_cast<size_t>(channels_[c])]);
    }
  } else {
    for (size_t c = 0; c < channels_.size(); ++c) {
      columns_[c][count_] = sample[static_cast<size_t>(channels_[c])];
    }
  }
  ++count_;
}

void ColumnBatch::Clear() {
  count_ = 0;
  if (capacity_ == 0) {
    for (auto& column : columns_) column.clear();
  }
}

void ColumnBatch::PackInto(v1::SampleBatch* batch, uint32_t stride) const {
  if (stride == 0) stride = 1;
  const uint32_t kept = count_ == 0 ? 0 : (count_ - 1) / stride + 1;
  batch->set_count(kept);
  std::string* data = batch->mutable_data();
  data->resize(size_t{kept} * channels_.size() * sizeof(double));
  char* out = data->data();
  std::vector<double> scratch;
  for (size_t c = 0; c < channels_.size(); ++c) {
    const double* column = columns_[c].data();
    if (stride == 1) {
      StoreLittleEndian(column, kept, out);
    } else {
      scratch.resize(kept);
      for (uint32_t i = 0; i < kept; ++i) scratch[i] = column[size_t{i} * stride];
      StoreLittleEndian(scratch.data(), kept, out);
    }
    out += size_t{kept} * sizeof(double);
  }
}

}  // namespace swingplate::service
