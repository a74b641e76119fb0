// The two fixed-capacity channels of the tick: the event buffer (overflow drops the newest and
// counts it) and the request queue (a power-of-two ring whose indices wrap).
#include <gtest/gtest.h>

#include <cstddef>
#include <thread>

#include "rad/controller/events.h"

namespace rad {
namespace {

Event EventAt(double time_s) {
  Event e;
  e.time_s = time_s;
  return e;
}

TEST(EventBuffer, OverflowDropsTheNewestAndCountsIt) {
  EventBuffer buffer;
  const std::size_t n = EventBuffer::kCapacity;
  for (std::size_t i = 0; i < n + 5; ++i) buffer.Push(EventAt(static_cast<double>(i)));
  ASSERT_EQ(buffer.size(), n);
  EXPECT_EQ(buffer.dropped(), 5u);
  // The oldest are kept in order; the five pushed past capacity are the ones lost.
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(buffer[i].time_s, static_cast<double>(i));
  EXPECT_EQ(buffer.end() - buffer.begin(), static_cast<std::ptrdiff_t>(n));
  // Draining makes room again; the drop count is cumulative, for the loop's statistics.
  buffer.Clear();
  EXPECT_TRUE(buffer.empty());
  buffer.Push(EventAt(99.0));
  EXPECT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer[0].time_s, 99.0);
  EXPECT_EQ(buffer.dropped(), 5u);
}

TEST(RequestQueue, FullQueueRefusesAndKeepsWhatItHolds) {
  SpscQueue<int, 8> q;
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(q.Push(i));
  EXPECT_FALSE(q.Push(8));
  int v = -1;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(q.Pop(&v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.Pop(&v));
  EXPECT_TRUE(q.Empty());
}

TEST(RequestQueue, IndicesWrapAroundTheRingManyTimes) {
  SpscQueue<int, 4> q;
  int next_in = 0;
  int next_out = 0;
  // Uneven fill levels so that head and tail cross the ring boundary at every offset.
  for (int round = 0; round < 1000; ++round) {
    const int push = 1 + round % 4;
    for (int k = 0; k < push; ++k) {
      if (q.Push(next_in)) ++next_in;
    }
    const int pop = 1 + (round * 7) % 4;
    int v = -1;
    for (int k = 0; k < pop && q.Pop(&v); ++k) EXPECT_EQ(v, next_out++);
  }
  int v = -1;
  while (q.Pop(&v)) EXPECT_EQ(v, next_out++);
  EXPECT_EQ(next_out, next_in);
  EXPECT_GT(next_in, 1000);
}

TEST(RequestQueue, OneProducerOneConsumerLoseNothingAcrossWraps) {
  RequestQueue q;
  constexpr int kCount = 100000;
  std::thread producer([&] {
    for (int i = 0; i < kCount; ++i) {
      while (!q.Push(static_cast<Request>(i % kNumRequests))) std::this_thread::yield();
    }
  });
  Request r{};
  for (int i = 0; i < kCount; ++i) {
    while (!q.Pop(&r)) std::this_thread::yield();
    ASSERT_EQ(static_cast<int>(r), i % kNumRequests) << "at " << i;
  }
  producer.join();
  EXPECT_TRUE(q.Empty());
}

}  // namespace
}  // namespace rad
