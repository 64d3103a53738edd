// StreamOutlet over a real gRPC call on loopback: a test service whose
// Simulate handler returns an outlet's reactor and hands the producer side to
// the test, which plays the producer while a real client stub reads. Checks:
// messages arrive in push order followed by the Close() status; the queue
// stays within its capacity; a parked writer resumes once the reader drains
// the queue to half, and at once on cancellation; a cancelled call refuses
// pushes and runs the cancel hook; a server shutdown cancels an open stream.
#include "service/stream_outlet.h"

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <thread>

#include "service/worker_pool.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::service {
namespace {

constexpr auto kPatience = std::chrono::seconds(30);  // the machine is loaded
using Outlet = StreamOutlet<v1::SimulateResponse>;

// Simulate opens an outlet with capacity = request.batch_size (a test-only
// meaning) and queues it for the test; each call's final status is recorded.
class OutletService final : public v1::SimulationService::CallbackService {
 public:
  explicit OutletService(WorkerPool* writer) : writer_(writer) {}

  grpc::ServerWriteReactor<v1::SimulateResponse>* Simulate(
      grpc::CallbackServerContext* /*context*/, const v1::SimulateRequest* request) override {
    Outlet::Endpoints ends =
        Outlet::Create(request->batch_size(), writer_, [this](const grpc::Status& s) {
          std::lock_guard<std::mutex> lock(mu_);
          done_.push_back(s);
          cv_.notify_all();
        });
    {
      std::lock_guard<std::mutex> lock(mu_);
      outlets_.push_back(ends.outlet);
    }
    cv_.notify_all();
    return ends.reactor;
  }

  std::shared_ptr<Outlet> NextOutlet() {
    std::unique_lock<std::mutex> lock(mu_);
    if (!cv_.wait_for(lock, kPatience, [this] { return !outlets_.empty(); })) return nullptr;
    std::shared_ptr<Outlet> outlet = outlets_.front();
    outlets_.pop_front();
    return outlet;
  }
  // The status the reactor's OnDone reported for the next finished call.
  std::optional<grpc::Status> NextDone() {
    std::unique_lock<std::mutex> lock(mu_);
    if (!cv_.wait_for(lock, kPatience, [this] { return !done_.empty(); })) return std::nullopt;
    grpc::Status s = done_.front();
    done_.pop_front();
    return s;
  }

 private:
  WorkerPool* const writer_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<Outlet>> outlets_;
  std::deque<grpc::Status> done_;
};

class StreamOutletTest : public ::testing::Test {
 protected:
  void SetUp() override { Start(&writer_); }
  void TearDown() override {
    if (server_) server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  }

  void Start(WorkerPool* writer) {
    server_.reset();  // a server must not outlive its service
    service_ = std::make_unique<OutletService>(writer);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    stub_ = v1::SimulationService::NewStub(grpc::CreateChannel("127.0.0.1:" + std::to_string(port),
                                                               grpc::InsecureChannelCredentials()));
  }

  // Opens a stream whose outlet holds `capacity` messages.
  std::unique_ptr<grpc::ClientReader<v1::SimulateResponse>> Open(grpc::ClientContext* context,
                                                                 uint32_t capacity) {
    v1::SimulateRequest request;
    request.set_batch_size(capacity);
    return stub_->Simulate(context, request);
  }

  static v1::SimulateResponse Message(uint64_t sequence, size_t bytes = 0) {
    v1::SimulateResponse m;
    m.mutable_batch()->set_sequence(sequence);
    m.mutable_batch()->set_data(std::string(bytes, 'x'));
    return m;
  }

  // Pushes big messages (no force) until the queue is full and stays full
  // for a second (the reader does not read, so the transport's flow-control
  // window has filled: no write completes any more), then parks the writer
  // with `resume`. Returns the messages pushed, or 0 if it never stalled.
  static uint64_t FillAndPark(Outlet* outlet, std::function<void()> resume) {
    for (uint64_t pushed = 0; pushed < 256;) {
      if (outlet->Push(Message(pushed, 256 << 10))) {
        ++pushed;
      } else if (!outlet->WaitForSpace(std::chrono::seconds(1)) && outlet->ParkUntilSpace(resume)) {
        return pushed;
      }  // else a write completed meanwhile: push again
    }
    return 0;
  }

  WorkerPool writer_{1};
  std::unique_ptr<OutletService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<v1::SimulationService::Stub> stub_;
};

TEST_F(StreamOutletTest, DeliversEveryMessageInPushOrderThenTheCloseStatus) {
  grpc::ClientContext context;
  auto reader = Open(&context, 8);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  std::thread producer([&] {
    for (uint64_t i = 0; i < 300; ++i) {
      v1::SimulateResponse m = Message(i, 100);
      while (!outlet->Push(std::move(m))) {
        if (!outlet->WaitForSpace(kPatience)) return;
      }
    }
    outlet->Close(grpc::Status(grpc::StatusCode::ABORTED, "the producer ends here"));
  });
  v1::SimulateResponse m;
  uint64_t expected = 0;
  while (reader->Read(&m)) {
    EXPECT_EQ(m.batch().sequence(), expected);
    ++expected;
  }
  producer.join();
  const grpc::Status status = reader->Finish();
  EXPECT_EQ(expected, 300u);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::ABORTED);
  EXPECT_EQ(status.error_message(), "the producer ends here");
  EXPECT_LE(outlet->high_water(), outlet->capacity());
  std::optional<grpc::Status> done = service_->NextDone();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->error_code(), grpc::StatusCode::ABORTED);
  EXPECT_TRUE(outlet->closed());
}

// A message that cannot be prepared for writing (no memory, on the writer's
// or a gRPC thread) ends the stream with RESOURCE_EXHAUSTED instead of
// aborting the server or hanging it with a write that never started; the
// producer sees the call as cancelled and its further pushes are refused.
TEST_F(StreamOutletTest, AMessageThatCannotBePreparedEndsTheStreamWithTheFailure) {
  grpc::ClientContext context;
  auto reader = Open(&context, 8);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  outlet->SetPrepare([](v1::SimulateResponse* m) {
    if (m->batch().sequence() == 2) throw std::bad_alloc();
  });
  for (uint64_t i = 0; i < 2; ++i) ASSERT_TRUE(outlet->Push(Message(i)));
  v1::SimulateResponse m;
  ASSERT_TRUE(reader->Read(&m));
  ASSERT_TRUE(reader->Read(&m));
  EXPECT_EQ(m.batch().sequence(), 1u);
  ASSERT_TRUE(outlet->Push(Message(2)));
  EXPECT_FALSE(reader->Read(&m));
  const grpc::Status status = reader->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  EXPECT_NE(status.error_message().find("stream write"), std::string::npos)
      << status.error_message();
  EXPECT_TRUE(outlet->cancelled());
  EXPECT_FALSE(outlet->Push(Message(3)));
  outlet->Close(grpc::Status::OK);  // ignored: the stream has ended
  std::optional<grpc::Status> done = service_->NextDone();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

TEST_F(StreamOutletTest, WritesStartOnTheProducersThreadWithoutAWriterPool) {
  TearDown();
  Start(nullptr);
  grpc::ClientContext context;
  auto reader = Open(&context, 4);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  for (uint64_t i = 0; i < 3; ++i) ASSERT_TRUE(outlet->Push(Message(i)));
  outlet->Close(grpc::Status::OK);
  v1::SimulateResponse m;
  uint64_t expected = 0;
  while (reader->Read(&m)) EXPECT_EQ(m.batch().sequence(), expected++);
  EXPECT_EQ(expected, 3u);
  EXPECT_TRUE(reader->Finish().ok());
}

TEST_F(StreamOutletTest, ParkedWriterResumesOnlyOnceTheReaderDrainsHalfTheQueue) {
  grpc::ClientContext context;
  auto reader = Open(&context, 4);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  std::promise<size_t> resumed;
  std::future<size_t> queued_at_resume = resumed.get_future();
  const uint64_t pushed = FillAndPark(outlet.get(), [&] { resumed.set_value(outlet->queued()); });
  ASSERT_GT(pushed, 0u) << "the stalled reader never filled the queue";
  EXPECT_LE(outlet->queued(), outlet->capacity());
  // Nobody reads: the parked writer stays parked.
  EXPECT_EQ(queued_at_resume.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout);

  std::thread client([&] {
    v1::SimulateResponse m;
    uint64_t expected = 0;
    while (reader->Read(&m)) EXPECT_EQ(m.batch().sequence(), expected++);
    EXPECT_EQ(expected, pushed + 1);
  });
  ASSERT_EQ(queued_at_resume.wait_for(kPatience), std::future_status::ready);
  EXPECT_LE(queued_at_resume.get(), outlet->capacity() / 2);
  EXPECT_TRUE(outlet->Push(Message(pushed)));  // the resumed writer continues
  outlet->Close(grpc::Status::OK);
  client.join();
  EXPECT_TRUE(reader->Finish().ok());
  EXPECT_LE(outlet->high_water(), outlet->capacity());
}

TEST_F(StreamOutletTest, CancelWakesTheParkedWriterRefusesPushesAndRunsTheHook) {
  grpc::ClientContext context;
  auto reader = Open(&context, 2);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  std::promise<void> resumed, hooked;
  ASSERT_GT(FillAndPark(outlet.get(), [&] { resumed.set_value(); }), 0u);
  outlet->OnCancelled([&] { hooked.set_value(); });
  EXPECT_FALSE(outlet->cancelled());

  context.TryCancel();
  EXPECT_EQ(resumed.get_future().wait_for(kPatience), std::future_status::ready);
  EXPECT_EQ(hooked.get_future().wait_for(kPatience), std::future_status::ready);
  EXPECT_TRUE(outlet->cancelled());
  EXPECT_TRUE(outlet->cancel_flag()->load());
  EXPECT_FALSE(outlet->Push(Message(0), /*force=*/true));
  EXPECT_EQ(outlet->queued(), 0u);  // cancellation drops the queue
  EXPECT_FALSE(outlet->ParkUntilSpace([] { ADD_FAILURE() << "parked after cancel"; }));
  bool hook_now = false;
  outlet->OnCancelled([&] { hook_now = true; });  // already cancelled: runs at once
  EXPECT_TRUE(hook_now);

  outlet->Close(grpc::Status::OK);
  std::optional<grpc::Status> done = service_->NextDone();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->error_code(), grpc::StatusCode::CANCELLED);
  v1::SimulateResponse m;
  while (reader->Read(&m)) {
  }
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
}

TEST_F(StreamOutletTest, ServerShutdownCancelsAnOpenStream) {
  grpc::ClientContext context;
  auto reader = Open(&context, 4);
  std::shared_ptr<Outlet> outlet = service_->NextOutlet();
  ASSERT_NE(outlet, nullptr);
  ASSERT_TRUE(outlet->Push(Message(0)));
  std::promise<void> cancelled;
  outlet->OnCancelled([&] { cancelled.set_value(); });
  std::thread shutdown(
      [&] { server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2)); });
  // A shutdown waits for open calls until its deadline, then cancels them.
  EXPECT_EQ(cancelled.get_future().wait_for(kPatience), std::future_status::ready);
  outlet->Close(grpc::Status::OK);
  shutdown.join();
  server_.reset();
  v1::SimulateResponse m;
  while (reader->Read(&m)) {
  }
  EXPECT_FALSE(reader->Finish().ok());
  EXPECT_TRUE(outlet->cancelled());
}

}  // namespace
}  // namespace swingplate::service
