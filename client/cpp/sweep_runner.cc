#include "sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "rpc_error.h"
#include "sweep_plan.h"

namespace swingplate::cli {
namespace {

// State shared by the worker threads.
class SweepState {
 public:
  SweepState(uint64_t total, const PointCallback& on_point, const ProgressCallback& on_progress)
      : seen_(total, false), total_(total), on_point_(on_point), on_progress_(on_progress) {}

  // Reports a point unless an earlier attempt already did.
  void Deliver(const v1::PointResult& point) {
    std::lock_guard lock(mutex_);
    const uint64_t index = point.index();  // in the whole sweep
    if (index >= total_ || seen_[index] || error_) return;
    seen_[index] = true;
    ++done_;
    if (on_point_) on_point_(point);
    if (on_progress_) on_progress_(done_, total_);
  }
  uint64_t MissingIn(const SweepChunk& chunk) {
    std::lock_guard lock(mutex_);
    uint64_t missing = 0;
    for (uint64_t i = chunk.first_index; i < chunk.first_index + chunk.count; ++i)
      missing += !seen_[i];
    return missing;
  }
  // The first error wins; the others' calls are cancelled.
  void Fail(CliError error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
    for (auto* context : active_) context->TryCancel();
  }
  uint64_t total() const { return total_; }
  bool failed() {
    std::lock_guard lock(mutex_);
    return error_.has_value();
  }
  std::optional<CliError> error() {
    std::lock_guard lock(mutex_);
    return error_;
  }
  bool Register(grpc::ClientContext* context) {
    std::lock_guard lock(mutex_);
    if (error_) return false;
    active_.insert(context);
    return true;
  }
  void Unregister(grpc::ClientContext* context) {
    std::lock_guard lock(mutex_);
    active_.erase(context);
  }

 private:
  std::mutex mutex_;
  std::vector<bool> seen_;
  uint64_t total_;
  uint64_t done_ = 0;
  std::optional<CliError> error_;
  std::set<grpc::ClientContext*> active_;
  const PointCallback& on_point_;
  const ProgressCallback& on_progress_;
};

// Worth another attempt on another replica.
bool Transient(grpc::StatusCode code) { return code == grpc::StatusCode::UNAVAILABLE; }

void RunChunk(v1::SimulationService::Stub& stub, const ConnectionOptions& connection,
              const v1::SweepSpec& spec, const SweepChunk& chunk, const SweepRunOptions& options,
              SweepState& state) {
  v1::SweepRequest request;
  *request.mutable_sweep() = spec;
  if (chunk.count < state.total()) {
    request.mutable_point_range()->set_first_point(chunk.first_index);
    request.mutable_point_range()->set_point_count(chunk.count);
  }
  if (options.history.channels_size() > 0 || options.history.max_samples() > 0) {
    *request.mutable_history() = options.history;
  }
  const int attempts = std::max(1, options.max_attempts);
  for (int attempt = 1;; ++attempt) {
    grpc::ClientContext context;
    ApplyDeadline(&context, connection, 0);
    if (!state.Register(&context)) return;
    auto reader = stub.RunSweep(&context, request);
    v1::SweepResponse response;
    while (reader->Read(&response)) {
      if (response.has_point()) state.Deliver(response.point());
    }
    const grpc::Status status = reader->Finish();
    state.Unregister(&context);
    if (state.failed()) return;
    if (status.ok()) {
      if (const uint64_t missing = state.MissingIn(chunk); missing > 0) {
        state.Fail({ExitCode::kServerError, "RunSweep ended without " + std::to_string(missing) +
                                                " of its " + std::to_string(chunk.count) +
                                                " points"});
      }
      return;
    }
    if (!Transient(status.error_code()) || attempt >= attempts) {
      CliError error = RpcError(status, "RunSweep", connection.target);
      if (chunk.count < state.total()) {
        error.message += "\n  (the call had sweep points " + std::to_string(chunk.first_index) +
                         ".." + std::to_string(chunk.first_index + chunk.count - 1) + ")";
      }
      state.Fail(std::move(error));
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200 << std::min(attempt - 1, 4)));
  }
}

}  // namespace

CliResult<uint64_t> RunSweepInChunks(const std::shared_ptr<grpc::Channel>& channel,
                                     const ConnectionOptions& connection, const v1::SweepSpec& spec,
                                     const SweepRunOptions& options, const PointCallback& on_point,
                                     const ProgressCallback& on_progress) {
  auto total = CountPoints(spec);
  if (!total.ok()) return total.error();
  const int parallel = std::max(1, options.parallel_calls);
  const uint64_t chunk_points =
      options.chunk_points > 0 ? options.chunk_points
                               : std::max<uint64_t>(1, (*total + 4 * parallel - 1) /
                                                           (4 * static_cast<uint64_t>(parallel)));
  const std::vector<SweepChunk> chunks = SplitSweep(*total, chunk_points);

  SweepState state(*total, on_point, on_progress);
  auto stub = v1::SimulationService::NewStub(channel);
  std::atomic<size_t> next{0};
  std::vector<std::thread> workers;
  const size_t threads = std::min<size_t>(static_cast<size_t>(parallel), chunks.size());
  for (size_t t = 0; t < threads; ++t) {
    workers.emplace_back([&] {
      for (size_t i = next++; i < chunks.size() && !state.failed(); i = next++) {
        RunChunk(*stub, connection, spec, chunks[i], options, state);
      }
    });
  }
  for (auto& worker : workers) worker.join();
  if (auto error = state.error()) return *error;
  return *total;
}

}  // namespace swingplate::cli
