#include "history_csv.h"

#include <bit>
#include <cstring>
#include <string>

#include "number_format.h"
#include "point_writers.h"

namespace swingplate::cli {

CliResult<std::vector<std::vector<double>>> DecodeBatch(const v1::SampleBatch& batch,
                                                        int channels) {
  const uint64_t count = batch.count();
  if (batch.data().size() != 8 * count * static_cast<uint64_t>(channels)) {
    return CliError{ExitCode::kServerError,
                    "sample batch " + std::to_string(batch.sequence()) + " has " +
                        std::to_string(batch.data().size()) + " bytes, expected " +
                        std::to_string(8 * count * channels) + " (" + std::to_string(count) +
                        " samples x " + std::to_string(channels) + " channels)"};
  }
  std::vector<std::vector<double>> columns(channels, std::vector<double>(count));
  const char* bytes = batch.data().data();
  for (int c = 0; c < channels; ++c) {
    std::memcpy(columns[c].data(), bytes + 8 * count * c, 8 * count);
    if constexpr (std::endian::native == std::endian::big) {
      for (double& v : columns[c]) {
        uint64_t bits;
        std::memcpy(&bits, &v, 8);
        bits = __builtin_bswap64(bits);
        std::memcpy(&v, &bits, 8);
      }
    }
  }
  return columns;
}

void HistoryCsvWriter::WriteHeader(const v1::StreamHeader& header) {
  channels_ = header.channels_size();
  for (int c = 0; c < channels_; ++c) {
    const auto& channel = header.channels(c);
    out_ << (c ? "," : "") << CsvField(CsvHeader(channel.name(), channel.unit()));
  }
  out_ << "\n";
}

CliStatus HistoryCsvWriter::WriteBatch(const v1::SampleBatch& batch) {
  auto columns = DecodeBatch(batch, channels_);
  if (!columns.ok()) return columns.error();
  std::string row;
  for (uint32_t i = 0; i < batch.count(); ++i) {
    row.clear();
    for (int c = 0; c < channels_; ++c) {
      if (c) row += ',';
      row += FormatDouble((*columns)[c][i]);
    }
    row += '\n';
    out_ << row;
  }
  rows_ += batch.count();
  return Success();
}

}  // namespace swingplate::cli
