// WorkerPool on its own: FIFO order, concurrency, tasks submitted from tasks,
// pending(), and Stop(): queued tasks still run, later ones are refused.
#include "service/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

namespace swingplate::service {
namespace {

constexpr auto kPatience = std::chrono::seconds(30);  // the machine is loaded

// A gate that tasks wait on until the test opens it.
class Gate {
 public:
  void Open() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      open_ = true;
    }
    cv_.notify_all();
  }
  bool Wait() {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, kPatience, [this] { return open_; });
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool open_ = false;
};

TEST(WorkerPoolTest, OneWorkerRunsTasksInSubmissionOrder) {
  WorkerPool pool(1);
  Gate gate;
  ASSERT_TRUE(pool.Submit([&] { gate.Wait(); }));  // holds the worker: the rest queue up
  std::mutex mu;
  std::vector<int> order;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(pool.Submit([&, i] {
      std::lock_guard<std::mutex> lock(mu);
      order.push_back(i);
    }));
  }
  EXPECT_EQ(pool.pending(), 101u);  // 100 queued + the running one
  gate.Open();
  pool.Stop();
  ASSERT_EQ(order.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(order[static_cast<size_t>(i)], i);
  EXPECT_EQ(pool.pending(), 0u);
}

TEST(WorkerPoolTest, TwoWorkersRunTwoTasksAtOnce) {
  WorkerPool pool(2);
  ASSERT_EQ(pool.size(), 2u);
  // Each task waits for the other to have started: possible only in parallel.
  std::promise<void> first, second;
  std::shared_future<void> first_started = first.get_future().share();
  std::shared_future<void> second_started = second.get_future().share();
  std::atomic<int> met{0};
  pool.Submit([&] {
    first.set_value();
    if (second_started.wait_for(kPatience) == std::future_status::ready) ++met;
  });
  pool.Submit([&] {
    second.set_value();
    if (first_started.wait_for(kPatience) == std::future_status::ready) ++met;
  });
  pool.Stop();
  EXPECT_EQ(met.load(), 2);
}

TEST(WorkerPoolTest, TaskMaySubmitATask) {
  WorkerPool pool(1);
  std::promise<int> inner;
  ASSERT_TRUE(pool.Submit([&] { EXPECT_TRUE(pool.Submit([&] { inner.set_value(7); })); }));
  std::future<int> value = inner.get_future();
  ASSERT_EQ(value.wait_for(kPatience), std::future_status::ready);
  EXPECT_EQ(value.get(), 7);
}

TEST(WorkerPoolTest, StopRunsQueuedTasksThenRefusesNewOnes) {
  WorkerPool pool(1);
  Gate gate;
  std::atomic<int> ran{0};
  ASSERT_TRUE(pool.Submit([&] { gate.Wait(); }));
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(pool.Submit([&] { ++ran; }));
  std::thread stopper([&] { pool.Stop(); });
  // Stop() has begun once Submit is refused; tasks accepted before that count.
  int accepted_meanwhile = 0;
  const auto deadline = std::chrono::steady_clock::now() + kPatience;
  while (pool.Submit([&] { ++ran; }) && std::chrono::steady_clock::now() < deadline) {
    ++accepted_meanwhile;
    std::this_thread::yield();
  }
  gate.Open();
  stopper.join();
  EXPECT_EQ(ran.load(), 10 + accepted_meanwhile);
  EXPECT_FALSE(pool.Submit([&] { ++ran; }));
  pool.Stop();  // a second Stop() is harmless
  EXPECT_EQ(ran.load(), 10 + accepted_meanwhile);
}

TEST(WorkerPoolTest, DestructorStopsAfterQueuedTasks) {
  std::atomic<int> ran{0};
  {
    WorkerPool pool(2);
    for (int i = 0; i < 50; ++i) pool.Submit([&] { ++ran; });
  }
  EXPECT_EQ(ran.load(), 50);
}

TEST(WorkerPoolTest, ZeroThreadsMeansTheAvailableCpus) {
  WorkerPool pool(0);
  EXPECT_EQ(pool.size(), WorkerPool::DefaultThreads());
  EXPECT_GE(pool.size(), 1u);
}

}  // namespace
}  // namespace swingplate::service
