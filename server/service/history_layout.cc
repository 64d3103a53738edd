#include "service/history_layout.h"

#include <algorithm>
#include <string>

#include "solver/channels.h"
#include "text/excerpt.h"

namespace swingplate::service {

std::vector<v1::ChannelDescriptor> HistoryLayout::Descriptors() const {
  std::vector<v1::ChannelDescriptor> out;
  out.reserve(channels.size());
  for (int c : channels) {
    const ChannelInfo& info = GetChannelInfo(c);
    v1::ChannelDescriptor d;
    d.set_name(std::string(info.name));
    d.set_unit(std::string(info.unit));
    d.set_description(std::string(info.description));
    out.push_back(std::move(d));
  }
  return out;
}

HistoryLayout ParseHistoryOptions(const v1::HistoryOptions& options, std::string_view prefix,
                                  Violations* violations) {
  HistoryLayout layout;
  layout.decimation = std::max<uint32_t>(1, options.decimation());
  layout.max_samples = options.max_samples();
  layout.channel_values = options.layout() == v1::SAMPLE_LAYOUT_COLUMNS;
  if (options.layout() != v1::SAMPLE_LAYOUT_UNSPECIFIED &&
      options.layout() != v1::SAMPLE_LAYOUT_PACKED && !layout.channel_values) {
    violations->Add(JoinFieldPath(prefix, "layout"),
                    "must be SAMPLE_LAYOUT_PACKED or SAMPLE_LAYOUT_COLUMNS, not " +
                        std::to_string(static_cast<int>(options.layout())));
  }
  if (options.channels().empty()) {
    for (int c = 0; c < kNumChannels; ++c) layout.channels.push_back(c);
    return layout;
  }
  std::vector<bool> seen(kNumChannels, false);
  for (int i = 0; i < options.channels_size(); ++i) {
    const std::string& name = options.channels(i);
    const std::string field = JoinFieldPath(prefix, "channels[" + std::to_string(i) + "]");
    const std::optional<int> channel = FindChannel(name);
    if (!channel) {
      violations->Add(field, "unknown channel " + Excerpt(name) + " (see ModelInfo.channels)");
    } else if (seen[static_cast<size_t>(*channel)]) {
      violations->Add(field, "channel " + Excerpt(name) + " is selected twice");
    } else {
      seen[static_cast<size_t>(*channel)] = true;
      layout.channels.push_back(*channel);
    }
  }
  return layout;
}

bool WantsHistory(const v1::HistoryOptions& options) {
  return options.max_samples() > 0 || !options.channels().empty();
}

uint32_t EffectiveDecimation(uint64_t total_samples, uint32_t decimation, uint64_t max_samples) {
  uint64_t k = std::max<uint32_t>(1, decimation);
  if (max_samples > 0 && total_samples > 0) {
    k = std::max<uint64_t>(k, (total_samples - 1) / max_samples + 1);
  }
  return static_cast<uint32_t>(std::min<uint64_t>(k, UINT32_MAX));
}

uint64_t DecimatedCount(uint64_t total_samples, uint32_t decimation) {
  if (total_samples == 0) return 0;
  return (total_samples - 1) / std::max<uint32_t>(1, decimation) + 1;
}

}  // namespace swingplate::service
