#include "tools/solve/csv_history_sink.h"

#include <algorithm>
#include <optional>
#include <string>

namespace swingplate::solve {
namespace {

// "%.17g" of a double needs at most 24 characters ("-1.2345678901234567e-308").
constexpr size_t kMaxNumberChars = 32;

}  // namespace

Result<std::vector<int>> ParseChannelList(std::string_view list) {
  std::vector<int> channels;
  if (list.empty()) {
    for (int c = 0; c < kNumChannels; ++c) channels.push_back(c);
    return channels;
  }
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    const std::optional<int> channel = FindChannel(name);
    if (!channel) {
      return Status::InvalidArgument(
          "--channels", "unknown channel \"" + std::string(name) +
                            "\" (names as in the summary's ModelInfo: t, phi1, N2, ...)");
    }
    channels.push_back(*channel);
    start = comma + 1;
  }
  return channels;
}

CsvHistorySink::CsvHistorySink(std::FILE* out, std::vector<int> channels, long every)
    : out_(out),
      channels_(std::move(channels)),
      every_(every < 1 ? 1 : every),
      row_(channels_.size() * kMaxNumberChars + 2) {}

void CsvHistorySink::WriteHeader() {
  for (size_t i = 0; i < channels_.size(); ++i) {
    const ChannelInfo& info = GetChannelInfo(channels_[i]);
    std::fprintf(out_, "%s%.*s [%.*s]", i == 0 ? "" : ",", static_cast<int>(info.name.size()),
                 info.name.data(), static_cast<int>(info.unit.size()), info.unit.data());
  }
  std::fputc('\n', out_);
}

void CsvHistorySink::OnSample(long index, const SampleValues& sample) {
  if (index % every_ != 0) return;
  char* p = row_.data();
  char* const end = row_.data() + row_.size();
  for (size_t i = 0; i < channels_.size(); ++i) {
    if (i != 0) *p++ = ',';
    const int n = std::snprintf(p, static_cast<size_t>(end - p), "%.17g",
                                sample[static_cast<size_t>(channels_[i])]);
    if (n > 0) p += n;
  }
  *p++ = '\n';
  std::fwrite(row_.data(), 1, static_cast<size_t>(p - row_.data()), out_);
  ++rows_;
}

}  // namespace swingplate::solve
