// StreamPump: one server-streaming gRPC call read by its own thread into a
// queue of at most `capacity` messages, taken by the HTTP thread that writes
// the browser's event stream.
//
// Why a thread and a small queue: the HTTP side must notice a closed browser
// while no message is due (a slow sweep point, a quiet job) and cancel the
// call at once (TryCancel), so it cannot sit in a blocking Read(). And the
// queue is the only buffer: when the browser reads slowly, the HTTP thread
// blocks in its socket write, the queue fills, the reader thread stops
// calling Read(), and gRPC's flow control stops the server (which parks its
// solver): the gateway holds at most `capacity` messages per stream plus
// gRPC's transport window, however large the run.
//
// Thread safety: Pop() from one consumer thread; Cancel() and the destructor
// from any thread. The destructor cancels the call if it is still running
// and joins the reader thread.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace swingplate::dashboard {

// Process-wide, for tests and the /api/gateway endpoint.
struct PumpGauges {
  static inline std::atomic<int64_t> active_calls{0};
  static inline std::atomic<int64_t> queued_messages{0};
  static inline std::atomic<int64_t> queued_bytes{0};
  static inline std::atomic<int64_t> cancelled_calls{0};
};

template <typename Response>
class StreamPump {
 public:
  using Starter =
      std::function<std::unique_ptr<grpc::ClientReader<Response>>(grpc::ClientContext*)>;
  enum class Next { kMessage, kTimeout, kEnd };

  StreamPump(std::unique_ptr<grpc::ClientContext> context, Starter start, size_t capacity)
      : context_(std::move(context)), capacity_(capacity) {
    PumpGauges::active_calls.fetch_add(1);
    thread_ = std::thread([this, start = std::move(start)] { Run(start); });
  }
  StreamPump(const StreamPump&) = delete;
  StreamPump& operator=(const StreamPump&) = delete;

  ~StreamPump() {
    Cancel();
    thread_.join();
    std::lock_guard lock(mutex_);
    for (const Response& m : queue_) Uncount(m);
    PumpGauges::active_calls.fetch_sub(1);
  }

  // The next message, or kTimeout after `wait`, or kEnd once the call ended
  // and every message was taken (then status() holds its status).
  Next Pop(Response* out, std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    if (!not_empty_.wait_for(lock, wait, [&] { return !queue_.empty() || finished_; })) {
      return Next::kTimeout;
    }
    if (queue_.empty()) return Next::kEnd;
    *out = std::move(queue_.front());
    queue_.pop_front();
    Uncount(*out);
    not_full_.notify_one();
    return Next::kMessage;
  }

  // Valid after Pop() returned kEnd.
  const grpc::Status& status() const { return status_; }

  // Cancels the call (the server sees CANCELLED at once) unless it ended.
  void Cancel() {
    {
      std::lock_guard lock(mutex_);
      if (finished_ || cancelled_) return;
      cancelled_ = true;
    }
    PumpGauges::cancelled_calls.fetch_add(1);
    context_->TryCancel();
    not_full_.notify_all();
  }

 private:
  static void Count(const Response& m, int sign) {
    PumpGauges::queued_messages.fetch_add(sign);
    PumpGauges::queued_bytes.fetch_add(sign * static_cast<int64_t>(m.ByteSizeLong()));
  }
  static void Uncount(const Response& m) { Count(m, -1); }

  void Run(const Starter& start) {
    std::unique_ptr<grpc::ClientReader<Response>> reader = start(context_.get());
    Response message;
    bool reading = true;
    while (reading && reader->Read(&message)) {
      std::unique_lock lock(mutex_);
      not_full_.wait(lock, [&] { return queue_.size() < capacity_ || cancelled_; });
      if (cancelled_) {
        reading = false;
        break;
      }
      Count(message, +1);
      queue_.push_back(std::move(message));
      message = Response();
      not_empty_.notify_one();
    }
    // After a cancel, Read() returns false promptly; Finish() needs that.
    while (!reading && reader->Read(&message)) {
    }
    grpc::Status status = reader->Finish();
    std::lock_guard lock(mutex_);
    status_ = std::move(status);
    finished_ = true;
    not_empty_.notify_all();
  }

  std::unique_ptr<grpc::ClientContext> context_;
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<Response> queue_;
  bool finished_ = false;
  bool cancelled_ = false;
  grpc::Status status_;
  std::thread thread_;
};

}  // namespace swingplate::dashboard
