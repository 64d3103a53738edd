#include "solver/sample_selection.h"

#include <algorithm>

namespace swingplate {

ChannelSelection ChannelSelection::All() {
  ChannelSelection s;
  for (int c = 0; c < kNumChannels; ++c) s.channels_.push_back(c);
  return s;
}

Result<ChannelSelection> ChannelSelection::FromNames(std::span<const std::string> names,
                                                     std::string_view field) {
  if (names.empty()) return All();
  ChannelSelection s;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::optional<int> c = FindChannel(names[i]);
    const std::string where = std::string(field) + "[" + std::to_string(i) + "]";
    if (!c)
      return Status::InvalidArgument(
          where, "unknown channel \"" + names[i] + "\" (see ModelInfo.channels)");
    if (std::find(s.channels_.begin(), s.channels_.end(), *c) != s.channels_.end())
      return Status::InvalidArgument(where, "channel \"" + names[i] + "\" is listed twice");
    s.channels_.push_back(*c);
  }
  return s;
}

DecimatingSink::DecimatingSink(ChannelSelection selection, int decimation, Callback callback)
    : selection_(std::move(selection)),
      decimation_(std::max(1, decimation)),
      callback_(std::move(callback)) {
  buffer_.resize(selection_.size());
}

void DecimatingSink::OnSample(long index, const SampleValues& sample) {
  last_ = sample;
  last_step_ = index;
  if (index % decimation_ == 0) {
    Deliver(sample);
    last_delivered_step_ = index;
  }
}

void DecimatingSink::Flush() {
  if (last_step_ >= 0 && last_delivered_step_ != last_step_) {
    Deliver(last_);
    last_delivered_step_ = last_step_;
  }
}

void DecimatingSink::Deliver(const SampleValues& sample) {
  const std::vector<int>& ch = selection_.channels();
  for (size_t i = 0; i < ch.size(); ++i) buffer_[i] = sample[static_cast<size_t>(ch[i])];
  callback_(next_index_++, buffer_);
}

}  // namespace swingplate
