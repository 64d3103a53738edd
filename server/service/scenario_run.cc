#include "service/scenario_run.h"

#include <string>

#include "convert/scenario_conversion.h"
#include "service/stop_sink.h"

namespace swingplate::service {
namespace {

// Forwards samples and events to an optional inner sink and stops on `stop`.
class ForwardingStopSink final : public SampleSink {
 public:
  ForwardingStopSink(const std::atomic<bool>* stop, SampleSink* inner)
      : stop_(stop), inner_(inner) {}
  void OnSample(long index, const SampleValues& sample) override {
    if (inner_ != nullptr) inner_->OnSample(index, sample);
  }
  void OnEvent(const Event& event) override {
    if (inner_ != nullptr) inner_->OnEvent(event);
  }
  bool ShouldStop() override {
    return stop_->load(std::memory_order_relaxed) || (inner_ != nullptr && inner_->ShouldStop());
  }
  bool NeedsLinkAngles() const override { return inner_ != nullptr && inner_->NeedsLinkAngles(); }

 private:
  const std::atomic<bool>* stop_;
  SampleSink* inner_;
};

}  // namespace

v1::Summary RunToSummary(const Scenario& scenario, std::string_view label,
                         const std::atomic<bool>* stop, SampleSink* sink) {
  ForwardingStopSink forwarding(stop, sink);
  Result<Summary> result = Simulate(scenario, &forwarding);
  v1::Summary message;
  if (result.ok()) {
    message = convert::ToMessage(*result);
  } else {
    message.set_status(v1::RUN_STATUS_INVALID);
    message.set_message(result.status().message());
  }
  message.set_label(std::string(label));
  return message;
}

}  // namespace swingplate::service
