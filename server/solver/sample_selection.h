// Sample selection: choose channels by name and keep every k-th step, for
// sinks that store or send histories (CSV files, streams, plots).
//
// ChannelSelection resolves names once (errors name the offending entry);
// DecimatingSink forwards the selected columns of every k-th sample (and the
// last sample of the run, so a history always ends where the run ended) to a
// callback, through a buffer sized once. No allocation per step.
//
// Thread safety: a DecimatingSink belongs to one run (one thread).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/channels.h"
#include "solver/simulation.h"
#include "status/status.h"

namespace swingplate {

class ChannelSelection {
 public:
  // All channels, in Channel order.
  static ChannelSelection All();
  // Names as in GetChannelInfo(); an empty list means all. `field` names the
  // request field for errors ("history.channels").
  static Result<ChannelSelection> FromNames(std::span<const std::string> names,
                                            std::string_view field);

  const std::vector<int>& channels() const { return channels_; }
  size_t size() const { return channels_.size(); }

 private:
  std::vector<int> channels_;
};

class DecimatingSink : public SampleSink {
 public:
  // Receives (decimated index, selected values). `decimation` >= 1.
  using Callback = std::function<void(long index, std::span<const double> values)>;

  DecimatingSink(ChannelSelection selection, int decimation, Callback callback);

  void OnSample(long index, const SampleValues& sample) override;
  // Call after Simulate() returns: delivers the run's last sample if the
  // decimation skipped it.
  void Flush();

  long delivered() const { return next_index_; }

 private:
  void Deliver(const SampleValues& sample);

  ChannelSelection selection_;
  int decimation_;
  Callback callback_;
  std::vector<double> buffer_;
  SampleValues last_{};
  long last_step_ = -1;
  long last_delivered_step_ = -1;
  long next_index_ = 0;
};

}  // namespace swingplate
