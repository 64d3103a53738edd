#include "service/point_runner.h"

#include <string>
#include <vector>

#include "convert/scenario_conversion.h"
#include "service/column_batch.h"
#include "service/rpc_errors.h"
#include "service/scenario_run.h"
#include "service/service_limits.h"
#include "solver/simulation.h"

namespace swingplate::service {
namespace {

// Records every `stride`-th sample's selected channels, up to a cap.
class HistoryRecorder final : public SampleSink {
 public:
  HistoryRecorder(const std::vector<int>& channels, uint32_t stride)
      : channels_(channels), columns_(channels.size()), stride_(stride) {}
  void OnSample(long index, const SampleValues& sample) override {
    ++total_;
    if (truncated_ || columns_.empty() || static_cast<uint64_t>(index) % stride_ != 0) return;
    if ((columns_.front().size() + 1) * columns_.size() > kMaxRecordedValues) {
      truncated_ = true;
      columns_.assign(columns_.size(), {});
      return;
    }
    for (size_t c = 0; c < channels_.size(); ++c) {
      columns_[c].push_back(sample[static_cast<size_t>(channels_[c])]);
    }
  }
  uint64_t total() const { return total_; }
  bool truncated() const { return truncated_; }
  const std::vector<std::vector<double>>& columns() const { return columns_; }

 private:
  const std::vector<int>& channels_;
  std::vector<std::vector<double>> columns_;
  uint32_t stride_;
  uint64_t total_ = 0;
  bool truncated_ = false;
};

grpc::Status TooLarge(uint64_t index, uint64_t bytes, const ServiceLimits& limits) {
  return ResourceExhausted("max_message_bytes", "the history of point " + std::to_string(index) +
                                                    " takes " + std::to_string(bytes) +
                                                    " bytes, limit " +
                                                    std::to_string(limits.max_message_bytes) +
                                                    "; set history.max_samples or fewer channels");
}

}  // namespace

grpc::Status CheckPointOptions(const PointOptions& options) {
  if (!options.history || options.layout.max_samples == 0) return grpc::Status::OK;
  const uint64_t bytes =
      options.layout.max_samples * options.layout.channels.size() * sizeof(double) +
      kPointOverheadBytes;
  if (bytes > options.limits.max_message_bytes) {
    return ResourceExhausted("max_message_bytes",
                             "history.max_samples " + std::to_string(options.layout.max_samples) +
                                 " x " + std::to_string(options.layout.channels.size()) +
                                 " channels would take " + std::to_string(bytes) +
                                 " bytes per point, limit " +
                                 std::to_string(options.limits.max_message_bytes));
  }
  return grpc::Status::OK;
}

grpc::Status RunPoint(const SweepPlan& plan, uint64_t index, const PointOptions& options,
                      const std::atomic<bool>* stop, v1::PointResult* result) {
  result->Clear();
  result->set_index(index);
  std::vector<v1::AxisValue> parameters;
  const v1::Scenario message = plan.PointScenario(index, &parameters);
  for (v1::AxisValue& p : parameters) *result->add_parameters() = std::move(p);
  Result<Scenario> scenario = convert::ResolveScenario(message);
  if (!scenario.ok()) {  // validated before the sweep started; kept as a guard
    result->mutable_summary()->set_status(v1::RUN_STATUS_INVALID);
    result->mutable_summary()->set_message(scenario.status().message());
    result->mutable_summary()->set_label(message.label());
    return grpc::Status::OK;
  }
  // Checked before the sweep started; applied again for DP45's capped budget.
  if (grpc::Status limit =
          ApplyRunLimits(&*scenario, options.limits, "point " + std::to_string(index));
      !limit.ok()) {
    return limit;
  }
  if (!options.history) {
    *result->mutable_summary() = RunToSummary(*scenario, message.label(), stop);
    return grpc::Status::OK;
  }

  const HistoryLayout& layout = options.layout;
  const uint32_t record_stride = layout.max_samples > 0 ? 1 : layout.decimation;
  HistoryRecorder recorder(layout.channels, record_stride);
  *result->mutable_summary() = RunToSummary(*scenario, message.label(), stop, &recorder);
  const uint32_t k = EffectiveDecimation(recorder.total(), layout.decimation, layout.max_samples);

  v1::History* history = result->mutable_history();
  for (v1::ChannelDescriptor& d : layout.Descriptors()) *history->add_channels() = std::move(d);
  history->set_decimation(k);
  v1::SampleBatch* samples = history->mutable_samples();
  if (!recorder.truncated()) {
    PackColumns(recorder.columns(), k / record_stride, samples);
  } else {
    const uint64_t bytes = DecimatedCount(recorder.total(), k) * layout.channels.size() * 8;
    if (layout.max_samples == 0 || bytes + kPointOverheadBytes > options.limits.max_message_bytes) {
      return TooLarge(index, bytes, options.limits);
    }
    HistoryRecorder again(layout.channels, k);
    *result->mutable_summary() = RunToSummary(*scenario, message.label(), stop, &again);
    PackColumns(again.columns(), 1, samples);
  }
  const uint64_t bytes = samples->data().size();
  if (bytes + kPointOverheadBytes > options.limits.max_message_bytes) {
    return TooLarge(index, bytes, options.limits);
  }
  if (layout.channel_values) {
    ToChannelValues(samples, {history->channels().begin(), history->channels().end()});
  }
  return grpc::Status::OK;
}

}  // namespace swingplate::service
