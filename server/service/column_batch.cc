#include "service/column_batch.h"

#include <algorithm>
#include <bit>
#include <cstring>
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
      for (int b = 0; b < 8; ++b)
        out[i * 8 + static_cast<size_t>(b)] = static_cast<char>(bits >> (8 * b));
    }
  }
}

}  // namespace

ColumnBatch::ColumnBatch(std::vector<int> channels, uint32_t capacity)
    : channels_(std::move(channels)), capacity_(std::max(1u, capacity)) {
  all_channels_ = channels_.size() == static_cast<size_t>(kNumChannels);
  for (size_t c = 0; all_channels_ && c < channels_.size(); ++c)
    all_channels_ = channels_[c] == static_cast<int>(c);
  rows_.resize(size_t{capacity_} * channels_.size());
}

void ColumnBatch::Append(const SampleValues& sample) {
  double* row = rows_.data() + size_t{count_} * channels_.size();
  if (all_channels_) {
    std::memcpy(row, sample.data(), sizeof(double) * static_cast<size_t>(kNumChannels));
  } else {
    for (size_t c = 0; c < channels_.size(); ++c)
      row[c] = sample[static_cast<size_t>(channels_[c])];
  }
  ++count_;
}

void ColumnBatch::MoveInto(v1::SampleBatch* batch) {
  batch->set_count(count_);
  batch->set_data(reinterpret_cast<const char*>(rows_.data()),
                  size_t{count_} * channels_.size() * sizeof(double));
  count_ = 0;
}

void ToWireLayout(v1::SampleBatch* batch, size_t channels) {
  const size_t count = batch->count();
  if (count == 0 || channels == 0) return;
  const std::string& rows = batch->data();
  std::vector<double> values(count * channels);
  std::memcpy(values.data(), rows.data(), values.size() * sizeof(double));
  std::string wire(values.size() * sizeof(double), '\0');
  std::vector<double> column(count);
  for (size_t c = 0; c < channels; ++c) {
    for (size_t i = 0; i < count; ++i) column[i] = values[i * channels + c];
    StoreLittleEndian(column.data(), count, wire.data() + c * count * sizeof(double));
  }
  batch->set_data(std::move(wire));
}

void ToChannelValues(v1::SampleBatch* batch, const std::vector<v1::ChannelDescriptor>& channels) {
  const size_t count = batch->count();
  const std::string& data = batch->data();
  if (data.size() != count * channels.size() * sizeof(double)) return;  // not ours to repair
  for (size_t c = 0; c < channels.size(); ++c) {
    v1::ChannelValues& column = *batch->add_columns();
    column.set_channel(channels[c].name());
    column.mutable_values()->Resize(static_cast<int>(count), 0.0);
    const char* in = data.data() + c * count * sizeof(double);
    for (size_t i = 0; i < count; ++i) {
      uint64_t bits = 0;
      for (int b = 0; b < 8; ++b)  // little-endian on the wire
        bits |= uint64_t{static_cast<unsigned char>(in[i * 8 + static_cast<size_t>(b)])} << (8 * b);
      column.set_values(static_cast<int>(i), std::bit_cast<double>(bits));
    }
  }
  batch->clear_data();
}

void PackColumns(const std::vector<std::vector<double>>& columns, uint32_t stride,
                 v1::SampleBatch* batch) {
  if (stride == 0) stride = 1;
  const size_t count = columns.empty() ? 0 : columns.front().size();
  const size_t kept = count == 0 ? 0 : (count - 1) / stride + 1;
  batch->set_count(static_cast<uint32_t>(kept));
  std::string* data = batch->mutable_data();
  data->resize(kept * columns.size() * sizeof(double));
  char* out = data->data();
  std::vector<double> scratch(kept);
  for (const std::vector<double>& column : columns) {
    const double* values = column.data();
    if (stride != 1) {
      for (size_t i = 0; i < kept; ++i) scratch[i] = column[i * stride];
      values = scratch.data();
    }
    StoreLittleEndian(values, kept, out);
    out += kept * sizeof(double);
  }
}

}  // namespace swingplate::service
