// TaskWindow on a real WorkerPool: the window bounds the items in flight,
// items start in the given order, `done` comes exactly once (stopped or not),
// Stop() ends launches, the gate holds them back until the next Pump().
#include "service/task_window.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "service/worker_pool.h"

namespace swingplate::service {
namespace {

constexpr auto kPatience = std::chrono::seconds(30);  // the machine is loaded

// What `done` reported: how often, and with which `stopped`.
struct DoneRecord {
  std::mutex mu;
  std::condition_variable cv;
  int calls = 0;
  bool stopped = false;

  TaskWindow::Done Callback() {
    return [this](bool s) {
      std::lock_guard<std::mutex> lock(mu);
      ++calls;
      stopped = s;
      cv.notify_all();
    };
  }
  int Calls() {
    std::lock_guard<std::mutex> lock(mu);
    return calls;
  }
  bool Stopped() {
    std::lock_guard<std::mutex> lock(mu);
    return stopped;
  }
  bool WaitForCall() {
    std::unique_lock<std::mutex> lock(mu);
    return cv.wait_for(lock, kPatience, [this] { return calls > 0; });
  }
};

TEST(TaskWindowTest, AtMostWindowItemsInFlight) {
  WorkerPool pool(4);
  std::atomic<int> in_flight{0}, most{0}, ran{0};
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, std::vector<uint64_t>(40, 0), 3,
      [&](uint64_t) {
        const int now = ++in_flight;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // overlap the items
        --in_flight;
        ++ran;
      },
      done.Callback());
  window->Pump();
  ASSERT_TRUE(done.WaitForCall());
  pool.Stop();
  EXPECT_EQ(ran.load(), 40);
  EXPECT_LE(most.load(), 3);
  EXPECT_EQ(window->finished(), 40u);
  EXPECT_EQ(window->total(), 40u);
  EXPECT_EQ(done.Calls(), 1);
  EXPECT_FALSE(done.Stopped());
}

TEST(TaskWindowTest, WindowOfOneRunsItemsInTheirOrder) {
  WorkerPool pool(2);
  const std::vector<uint64_t> items = {5, 3, 9, 1, 7, 0};
  std::mutex mu;
  std::vector<uint64_t> order;
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, items, 1,
      [&](uint64_t item) {
        std::lock_guard<std::mutex> lock(mu);
        order.push_back(item);
      },
      done.Callback());
  window->Pump();
  ASSERT_TRUE(done.WaitForCall());
  pool.Stop();
  EXPECT_EQ(order, items);
  EXPECT_EQ(done.Calls(), 1);
}

TEST(TaskWindowTest, NoItemsIsDoneAtOnce) {
  WorkerPool pool(1);
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, {}, 4, [](uint64_t) {}, done.Callback());
  window->Pump();
  EXPECT_EQ(done.Calls(), 1);  // called from Pump() itself
  EXPECT_FALSE(done.Stopped());
  window->Pump();
  window->Stop();
  EXPECT_EQ(done.Calls(), 1);
}

TEST(TaskWindowTest, StopEndsLaunchesAndReportsStoppedOnceTheRunningItemReturns) {
  WorkerPool pool(2);
  std::promise<void> started;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran{0};
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, {0, 1, 2, 3, 4, 5, 6, 7}, 1,
      [&](uint64_t item) {
        ++ran;
        if (item == 0) {
          started.set_value();
          released.wait_for(kPatience);
        }
      },
      done.Callback());
  window->Pump();
  ASSERT_EQ(started.get_future().wait_for(kPatience), std::future_status::ready);
  window->Stop();
  EXPECT_EQ(done.Calls(), 0);  // item 0 still runs
  release.set_value();
  ASSERT_TRUE(done.WaitForCall());
  pool.Stop();
  EXPECT_EQ(ran.load(), 1);
  EXPECT_EQ(window->finished(), 1u);
  EXPECT_EQ(done.Calls(), 1);
  EXPECT_TRUE(done.Stopped());
}

TEST(TaskWindowTest, ClosedGateHoldsItemsUntilTheNextPump) {
  WorkerPool pool(2);
  std::atomic<bool> open{false};
  std::atomic<int> ran{0}, asked{0};
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, {0, 1, 2, 3}, 2, [&](uint64_t) { ++ran; }, done.Callback(),
      [&] {
        ++asked;
        return open.load();
      });
  window->Pump();
  EXPECT_EQ(asked.load(), 1);  // asked once, refused: nothing submitted
  EXPECT_EQ(pool.pending(), 0u);
  EXPECT_EQ(done.Calls(), 0);
  open = true;
  window->Pump();
  ASSERT_TRUE(done.WaitForCall());
  pool.Stop();
  EXPECT_EQ(ran.load(), 4);
  EXPECT_FALSE(done.Stopped());
}

// Pumps race each other and the gate sometimes refuses (a slow reader's
// stream): every item still runs exactly once. An item reserved before the
// gate and handed back after a refusal once let a racing Pump run the next
// item twice and skip this one (a sweep ended without one of its points).
TEST(TaskWindowTest, RacingPumpsAndARefusingGateRunEveryItemExactlyOnce) {
  constexpr int kItems = 2000;
  WorkerPool pool(4);
  std::vector<std::atomic<int>> runs(kItems);
  std::atomic<unsigned> asked{0};
  DoneRecord done;
  std::vector<uint64_t> items(kItems);
  for (int i = 0; i < kItems; ++i) items[i] = static_cast<uint64_t>(i);
  auto window = TaskWindow::Create(
      &pool, std::move(items), 8, [&](uint64_t i) { ++runs[i]; }, done.Callback(),
      [&] { return ++asked % 3 != 0; });
  std::atomic<bool> finished{false};
  std::vector<std::thread> pumps;
  for (int t = 0; t < 3; ++t) {
    pumps.emplace_back([&] {
      while (!finished.load()) window->Pump();
    });
  }
  const bool called = done.WaitForCall();
  finished = true;
  for (std::thread& t : pumps) t.join();
  pool.Stop();
  ASSERT_TRUE(called);
  EXPECT_FALSE(done.Stopped());
  int wrong = 0;
  for (int i = 0; i < kItems; ++i) wrong += runs[i].load() != 1;
  EXPECT_EQ(wrong, 0) << "items that did not run exactly once";
  EXPECT_EQ(done.Calls(), 1);
}

TEST(TaskWindowTest, StoppedPoolEndsTheWindowAsStopped) {
  WorkerPool pool(1);
  pool.Stop();
  std::atomic<int> ran{0};
  DoneRecord done;
  auto window = TaskWindow::Create(
      &pool, {0, 1, 2}, 2, [&](uint64_t) { ++ran; }, done.Callback());
  window->Pump();
  EXPECT_EQ(ran.load(), 0);
  EXPECT_EQ(done.Calls(), 1);
  EXPECT_TRUE(done.Stopped());
}

}  // namespace
}  // namespace swingplate::service
