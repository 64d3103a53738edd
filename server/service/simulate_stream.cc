#include "service/simulate_stream.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <string>
#include <utility>

#include "convert/scenario_conversion.h"
#include "service/call_guard.h"
#include "service/call_log.h"
#include "service/coarse_clock.h"
#include "service/column_batch.h"
#include "service/history_layout.h"
#include "service/rpc_errors.h"
#include "service/stop_sink.h"
#include "service/stream_outlet.h"
#include "service/stream_slots.h"
#include "solver/simulation.h"
#include "solver/work_bound.h"

namespace swingplate::service {
namespace {

constexpr uint32_t kMaxBatchSize = 8192;
// Default batch: as many samples as fit in ~80 KiB of data. Why bytes, not a
// sample count: on this 2-core machine the transport competes with the
// solver for the caches, and 80 KiB messages gave the least overhead over the
// in-library solve (all 39 channels: 64 samples +18 %, 128 +16 %, 256 +14 %,
// 512 +26 %, 1024 +26-28 %); with few channels a batch stays "a few
// thousand" samples, not tens of messages per millisecond.
constexpr uint64_t kDefaultBatchBytes = 80 * 1024;
constexpr uint32_t kMinDefaultBatchSize = 64;
// Flush interval without max_batch_latency_s: a live view (a chart redrawn at
// 20-60 frames per second) sees samples within about a frame or three.
constexpr double kDefaultMaxBatchLatencySeconds = 0.05;
constexpr double kMaxBatchLatencySeconds = 3600.0;

uint32_t DefaultBatchSize(size_t channels) {
  const uint64_t fit = kDefaultBatchBytes / (sizeof(double) * std::max<size_t>(channels, 1));
  return static_cast<uint32_t>(std::clamp<uint64_t>(fit, kMinDefaultBatchSize, kMaxBatchSize));
}
// Bytes a SampleBatch message adds to its data (tags, sequence, counts).
constexpr uint64_t kBatchOverheadBytes = 64;
// SAMPLE_LAYOUT_COLUMNS: each channel's list adds its name (at most 19
// characters) and field tags and lengths, under 48 bytes.
constexpr uint64_t kChannelValuesOverheadBytes = 48;
// Events held for the batch that reaches their step: beyond this many the
// partial batch leaves early (~200 KiB per stream at most).
constexpr size_t kMaxPendingEvents = 4096;

using Outlet = StreamOutlet<v1::SimulateResponse>;

v1::Event ToEventMessage(const Event& e) {
  v1::Event m;
  switch (e.kind) {
    case Event::Kind::kSemicycleEnd:
      m.set_kind(v1::Event::SEMICYCLE_END);
      break;
    case Event::Kind::kFrictionSignChange:
      m.set_kind(v1::Event::FRICTION_SIGN_CHANGE);
      break;
    case Event::Kind::kFrictionLocking:
      m.set_kind(v1::Event::FRICTION_LOCKING);
      break;
    case Event::Kind::kNonConvergence:
      m.set_kind(v1::Event::NON_CONVERGENCE);
      break;
  }
  m.set_time_s(e.time);
  m.set_step(static_cast<uint64_t>(std::max<long>(0, e.step)));
  m.set_hinge(static_cast<uint32_t>(std::max(0, e.hinge)));
  m.set_value(e.value);
  return m;
}

// The run's sample count as far as the scenario tells it before the run: exact
// for RK4 with a final time (FixedStepRunSamples), an upper bound for RK4
// with a semicycle stop, 0 (unknown) for DP45.
struct KnownLength {
  uint64_t samples = 0;
  bool exact = false;
};
KnownLength LengthBeforeRun(const Scenario& s) {
  return {FixedStepRunSamples(s), s.solver.integrator == IntegratorKind::kRungeKutta4 &&
                                      s.stop.kind == StopCondition::Kind::kFinalTime};
}

class SimulateCall : public std::enable_shared_from_this<SimulateCall> {
 public:
  SimulateCall(const ServiceEnvironment& env, Scenario scenario, v1::Scenario requested,
               HistoryLayout layout, uint32_t batch_size, int64_t max_latency_ns,
               uint64_t resume_from, bool include_events, std::shared_ptr<Outlet> outlet)
      : env_(env),
        scenario_(std::move(scenario)),
        requested_(std::move(requested)),
        label_(requested_.label()),
        layout_(std::move(layout)),
        batch_size_(batch_size),
        max_latency_ns_(max_latency_ns),
        resume_from_(resume_from),
        include_events_(include_events),
        outlet_(std::move(outlet)),
        batch_(layout_.channels, batch_size_),
        next_sample_(resume_from) {}

  void Schedule() {
    auto self = shared_from_this();
    if (!env_.pool->Submit([self] {
          if (grpc::Status s = Guard("Simulate", [&] { self->Produce(); }); !s.ok()) {
            self->outlet_->Close(std::move(s));
          }
        })) {
      outlet_->Close(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    }
  }

 private:
  // The sink of one (re)run: keeps every k-th sample from next_sample_ on.
  class Sink final : public SampleSink {
   public:
    explicit Sink(SimulateCall* call) : call_(call) {}
    void OnSample(long index, const SampleValues& sample) override {
      if (!stopped_) stopped_ = !call_->OnSample(static_cast<uint64_t>(index), sample);
    }
    void OnEvent(const Event& event) override {
      if (!stopped_) stopped_ = !call_->OnEvent(event, &events_seen_);
    }
    bool ShouldStop() override {
      if (!stopped_) stopped_ = !call_->EmitIfDue();
      return stopped_ || call_->outlet_->cancel_flag()->load(std::memory_order_relaxed);
    }

   private:
    SimulateCall* call_;
    bool stopped_ = false;
    uint64_t events_seen_ = 0;
  };

  enum class Outcome { kRunning, kParked, kCancelled, kLimit, kStalled };

  void Produce() {
    if (outlet_->cancelled()) return CloseCancelled();
    outcome_ = Outcome::kRunning;
    if (!header_sent_ && !SendHeader()) return;

    batch_.Clear();
    pending_events_.clear();
    Sink sink(this);
    Result<Summary> result = Simulate(scenario_, &sink);
    if (!result.ok()) return outlet_->Close(ToGrpcStatus(result.status(), "scenario"));
    switch (outcome_) {
      case Outcome::kParked:
        return Park();
      case Outcome::kCancelled:
        return CloseCancelled();
      case Outcome::kLimit:
        return outlet_->Close(ResourceExhausted(
            "max_samples_per_call", "the stream would send more than " +
                                        std::to_string(env_.limits.max_samples_per_call) +
                                        " samples"));
      case Outcome::kStalled:
        return outlet_->Close(ResourceExhausted(
            "stream_stall_timeout",
            "the reader took no message for " + std::to_string(env_.stream_stall_timeout.count()) +
                " ms after the run had been restarted " + std::to_string(restarts_) +
                " times for it (max_stream_restarts); resume with resume_from_sample = " +
                std::to_string(next_sample_)));
      case Outcome::kRunning:
        break;
    }
    if (outlet_->cancelled() || result->status == RunStatus::kCancelled) return CloseCancelled();
    if (batch_.count() > 0) EmitBatch(/*force=*/true);
    EmitEvents(pending_events_.size(), /*force=*/true);  // past the last sample
    v1::SimulateResponse summary;
    *summary.mutable_summary() = convert::ToMessage(*result);
    summary.mutable_summary()->set_label(label_);
    outlet_->Push(std::move(summary), /*force=*/true, /*defer_write=*/false);
    outlet_->Close(grpc::Status::OK);
  }

  // Works out the effective decimation and sends the StreamHeader.
  bool SendHeader() {
    decimation_ = layout_.decimation;
    if (layout_.max_samples > 0) {
      const KnownLength known = LengthBeforeRun(scenario_);
      uint64_t total = known.samples;
      if (!known.exact &&
          (total == 0 || DecimatedCount(total, decimation_) > layout_.max_samples)) {
        StopSink counter(outlet_->cancel_flag());
        Result<Summary> counted = Simulate(scenario_, &counter);
        if (!counted.ok()) {
          outlet_->Close(ToGrpcStatus(counted.status(), "scenario"));
          return false;
        }
        if (outlet_->cancelled() || counted->status == RunStatus::kCancelled) {
          CloseCancelled();
          return false;
        }
        total = static_cast<uint64_t>(counter.samples());
      }
      decimation_ = EffectiveDecimation(total, decimation_, layout_.max_samples);
    }
    v1::SimulateResponse response;
    v1::StreamHeader* header = response.mutable_header();
    *header->mutable_resolved() = convert::ResolvedMessage(requested_, scenario_);
    Result<InitialState> initial = ComputeInitialState(scenario_);
    if (initial.ok()) {
      *header->mutable_initial() = convert::ToMessage(*initial);
    } else if (initial.status().code() == StatusCode::kInvalidArgument) {
      outlet_->Close(ToGrpcStatus(initial.status(), "scenario"));
      return false;
    }  // otherwise the run fails the same way and its Summary says why
    for (v1::ChannelDescriptor& d : layout_.Descriptors()) *header->add_channels() = std::move(d);
    header->set_decimation(decimation_);
    header->set_step_s(scenario_.solver.step);
    outlet_->Push(std::move(response), /*force=*/true);
    header_sent_ = true;
    return true;
  }

  // Returns false to end the run.
  bool OnSample(uint64_t index, const SampleValues& sample) {
    if (index % decimation_ != 0) return true;
    const uint64_t d = index / decimation_;
    if (d < next_sample_ + batch_.count()) return true;  // already sent (or before resume)
    if (d - resume_from_ >= env_.limits.max_samples_per_call) {
      outcome_ = Outcome::kLimit;
      return false;
    }
    if (batch_.full() && !EmitBatch(/*force=*/false)) return false;  // not polled since
    if (batch_.count() == 0) batch_deadline_ns_ = CoarseNowNanoseconds() + max_latency_ns_;
    batch_.Append(sample);
    return true;
  }

  // Polled once per step, after the step's sample and events: a full batch
  // leaves here (so that it carries the count of its step's events), and so
  // does one whose oldest sample has waited max_batch_latency_s (the flush
  // interval). False ends the run as OnSample's does.
  bool EmitIfDue() {
    if (batch_.count() == 0) return true;
    if (!batch_.full() && CoarseNowNanoseconds() < batch_deadline_ns_) return true;
    return EmitBatch(/*force=*/false);
  }

  // Events follow the batch that reaches their step (its last sample's step
  // >= the event's; SampleBatch.events_following counts them), those past
  // the last sample precede the summary. A client that resumes from the end
  // of its last complete batch (with its events) gets the events after that
  // batch's last sample: none twice, none lost. An event of a batch that has
  // already left (a rerun after a park) goes at once.
  bool OnEvent(const Event& event, uint64_t* events_seen) {
    if (!include_events_) return true;
    const uint64_t step = static_cast<uint64_t>(std::max<long>(0, event.step));
    if (resume_from_ > 0 && step <= LastStepOf(resume_from_)) return true;
    if ((*events_seen)++ < events_sent_) return true;  // sent before a park
    pending_events_.push_back(ToEventMessage(event));
    if (next_sample_ > resume_from_ && step <= LastStepOf(next_sample_))
      return EmitEvents(pending_events_.size(), /*force=*/false);
    if (pending_events_.size() < kMaxPendingEvents) return true;
    // Too many held: the partial batch leaves now; events past its last
    // sample (a decimation gap of thousands of events) go without it.
    if (batch_.count() > 0 && !EmitBatch(/*force=*/false)) return false;
    return EmitEvents(pending_events_.size(), /*force=*/false);
  }

  // The step of the last sample before decimated sample `end` (end > 0).
  uint64_t LastStepOf(uint64_t end) const { return (end - 1) * decimation_; }

  // Pending events with a step up to `last_step`, in order.
  size_t EventsUpTo(uint64_t last_step) const {
    size_t n = 0;
    while (n < pending_events_.size() && pending_events_[n].step() <= last_step) ++n;
    return n;
  }

  // Sends the first `count` pending events.
  bool EmitEvents(size_t count, bool force) {
    for (; count > 0; --count) {
      v1::SimulateResponse response;
      *response.mutable_event() = std::move(pending_events_.front());
      pending_events_.pop_front();
      if (!Emit(std::move(response), force)) return false;  // recomputed by the rerun
      ++events_sent_;
    }
    return true;
  }

  bool EmitBatch(bool force) {
    v1::SimulateResponse response;
    v1::SampleBatch* batch = response.mutable_batch();
    batch->set_sequence(sequence_);
    batch->set_first_sample(next_sample_);
    const uint32_t count = batch_.count();
    const size_t events = EventsUpTo(LastStepOf(next_sample_ + count));
    batch->set_events_following(static_cast<uint32_t>(events));
    batch_.MoveInto(batch);
    if (!Emit(std::move(response), force)) return false;  // the samples are recomputed on resume
    ++sequence_;
    next_sample_ += count;
    return EmitEvents(events, force);
  }

  // Pushes, waiting a little for a slow reader; false (with outcome_ set)
  // when the call was cancelled or the reader is stalled.
  bool Emit(v1::SimulateResponse response, bool force) {
    // The forced tail (last batch, summary) is written from this thread: the
    // run is over, a hand-off would only add latency.
    if (force)
      return outlet_->Push(std::move(response), true, /*defer_write=*/false) || Cancelled();
    while (!outlet_->Push(std::move(response), false)) {
      if (outlet_->cancelled()) return Cancelled();
      if (outlet_->WaitForSpace(env_.park_after)) continue;
      if (outlet_->cancelled()) return Cancelled();
      // Bounded replay: a park frees the worker but its resume recomputes
      // from t = 0, so a stream parks at most max_stream_restarts times (its
      // CPU <= 1 + that many runs); then its run waits for the reader on
      // its worker, up to stream_stall_timeout for each message.
      if (restarts_ < env_.max_stream_restarts) {
        outcome_ = Outcome::kParked;
        return false;
      }
      if (!outlet_->WaitForSpace(env_.stream_stall_timeout)) {
        if (outlet_->cancelled()) return Cancelled();
        outcome_ = Outcome::kStalled;
        return false;
      }
    }
    return true;
  }

  bool Cancelled() {
    outcome_ = Outcome::kCancelled;
    return false;
  }

  void Park() {
    ++restarts_;
    Log(LogLevel::kDebug, "stream parked",
        {{"method", "Simulate"}, {"next_sample", std::to_string(next_sample_)}});
    auto self = shared_from_this();
    if (!outlet_->ParkUntilSpace([self] { self->Schedule(); })) Schedule();
  }

  void CloseCancelled() {
    outlet_->Close(grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled"));
  }

 private:
  const ServiceEnvironment& env_;
  const Scenario scenario_;
  const v1::Scenario requested_;  // as the client sent it (the header's provenance)
  const std::string label_;
  const HistoryLayout layout_;
  const uint32_t batch_size_;
  const int64_t max_latency_ns_;
  const uint64_t resume_from_;
  const bool include_events_;
  std::shared_ptr<Outlet> outlet_;

  // Producer state: survives parks, touched by one task at a time.
  ColumnBatch batch_;
  uint32_t decimation_ = 1;
  bool header_sent_ = false;
  uint64_t next_sample_;                  // first decimated sample not yet sent
  uint64_t sequence_ = 0;                 // next batch's sequence number
  uint64_t events_sent_ = 0;              // events sent in this call
  int64_t batch_deadline_ns_ = 0;         // CoarseNowNanoseconds() by which batch_ leaves
  uint32_t restarts_ = 0;                 // parks so far (each resume reruns from t = 0)
  std::deque<v1::Event> pending_events_;  // of this run, waiting for their batch
  Outcome outcome_ = Outcome::kRunning;
};

}  // namespace

namespace {

// Everything after the outlet exists: validation, limits, the producer.
void BeginSimulate(const v1::SimulateRequest& request, const ServiceEnvironment& env,
                   const std::shared_ptr<Outlet>& outlet) {
  Violations violations;
  Result<Scenario> scenario = convert::ResolveScenario(request.scenario());
  if (!scenario.ok()) violations.Add(scenario.status(), "scenario");
  HistoryLayout layout = ParseHistoryOptions(request.history(), "history", &violations);
  const uint32_t batch_size =
      request.batch_size() == 0 ? DefaultBatchSize(layout.channels.size()) : request.batch_size();
  if (batch_size > kMaxBatchSize) {
    violations.Add("batch_size", "must be in 1.." + std::to_string(kMaxBatchSize));
  }
  const double latency_s = request.max_batch_latency_s() == 0 ? kDefaultMaxBatchLatencySeconds
                                                              : request.max_batch_latency_s();
  if (!(latency_s >= 0 && latency_s <= kMaxBatchLatencySeconds)) {
    violations.Add("max_batch_latency_s", "must be in 0..3600 s (0: the default, 0.05 s)");
  }
  if (!violations.empty()) {
    outlet->Close(violations.ToStatus());
    return;
  }
  if (grpc::Status limit = ApplyRunLimits(&*scenario, env.limits, "scenario"); !limit.ok()) {
    outlet->Close(limit);
    return;
  }
  const uint64_t batch_bytes =
      uint64_t{batch_size} * layout.channels.size() * sizeof(double) + kBatchOverheadBytes +
      (layout.channel_values ? kChannelValuesOverheadBytes * layout.channels.size() : 0);
  if (batch_bytes > env.limits.max_message_bytes) {
    outlet->Close(ResourceExhausted(
        "max_message_bytes", "a batch of " + std::to_string(batch_size) + " samples x " +
                                 std::to_string(layout.channels.size()) + " channels takes " +
                                 std::to_string(batch_bytes) + " bytes, limit " +
                                 std::to_string(env.limits.max_message_bytes)));
    return;
  }
  // Batches leave the solver row-major; the writing thread transposes them.
  outlet->SetPrepare(
      [channels = layout.channels.size(),
       names = layout.channel_values ? layout.Descriptors() : std::vector<v1::ChannelDescriptor>()](
          v1::SimulateResponse* response) {
        if (!response->has_batch()) return;
        ToWireLayout(response->mutable_batch(), channels);
        if (!names.empty()) ToChannelValues(response->mutable_batch(), names);
      });
  auto call = std::make_shared<SimulateCall>(
      env, std::move(scenario).value(), request.scenario(), std::move(layout), batch_size,
      static_cast<int64_t>(std::llround(latency_s * 1e9)), request.resume_from_sample(),
      request.include_events(), outlet);
  call->Schedule();
}

}  // namespace

grpc::ServerWriteReactor<v1::SimulateResponse>* StartSimulate(grpc::CallbackServerContext* context,
                                                              const v1::SimulateRequest& request,
                                                              const ServiceEnvironment& env) {
  (void)context;
  OpenedStream<Outlet> opened =
      OpenStream<Outlet>(env, std::make_shared<CallRecord>("Simulate", 1));
  Outlet::Endpoints& ends = opened.ends;
  if (!opened.admitted) return ends.reactor;
  grpc::Status s = Guard("Simulate", [&] { BeginSimulate(request, env, ends.outlet); });
  if (!s.ok()) ends.outlet->Close(std::move(s));
  return ends.reactor;
}

}  // namespace swingplate::service
