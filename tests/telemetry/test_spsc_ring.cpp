// The real-time ring (telemetry/spsc_ring.hpp): order kept across wrap-around, a full ring drops
// and counts (never overwrites, never blocks), and a producer and a consumer on two threads lose
// nothing they did not count and never reorder (every record carries its sequence number).
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>
#include <type_traits>

#include "telemetry/live_sample.hpp"
#include "telemetry/spsc_ring.hpp"

namespace armbench::telemetry {
namespace {

struct Numbered {
  std::uint64_t seq;
  std::uint64_t check;  // a function of seq: a torn copy would not match
};
Numbered numbered(std::uint64_t seq) { return {seq, seq * 0x9e3779b97f4a7c15ULL + 1}; }

TEST(SpscRing, CapacityIsRoundedUpToAPowerOfTwo) {
  EXPECT_EQ(SpscRing<Numbered>(1).capacity(), 1u);
  EXPECT_EQ(SpscRing<Numbered>(5).capacity(), 8u);
  EXPECT_EQ(SpscRing<Numbered>(4096).capacity(), 4096u);
  EXPECT_THROW(SpscRing<Numbered>(0), std::invalid_argument);
}

TEST(SpscRing, KeepsOrderAcrossManyWrapArounds) {
  SpscRing<Numbered> ring(4);
  std::uint64_t next_in = 0, next_out = 0;
  Numbered out{};
  for (int round = 0; round < 100; ++round) {
    const int burst = 1 + round % 4;  // 1..4 in, then all out: the indices wrap every few rounds
    for (int i = 0; i < burst; ++i) ASSERT_TRUE(ring.try_push(numbered(next_in++)));
    while (ring.try_pop(out)) {
      ASSERT_EQ(out.seq, next_out++);
      ASSERT_EQ(out.check, numbered(out.seq).check);
    }
  }
  EXPECT_EQ(next_out, next_in);
  EXPECT_EQ(ring.pushed(), next_in);
  EXPECT_EQ(ring.dropped(), 0u);
  EXPECT_FALSE(ring.try_pop(out));
}

TEST(SpscRing, AFullRingDropsAndCountsTheNewRecordAndKeepsTheOldOnes) {
  SpscRing<Numbered> ring(8);
  for (std::uint64_t i = 0; i < 8; ++i) ASSERT_TRUE(ring.try_push(numbered(i)));
  for (std::uint64_t i = 8; i < 13; ++i) EXPECT_FALSE(ring.try_push(numbered(i)));
  EXPECT_EQ(ring.dropped(), 5u);
  EXPECT_EQ(ring.pushed(), 8u);
  Numbered out{};
  for (std::uint64_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out.seq, i);  // the oldest survive; nothing was overwritten
  }
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_TRUE(ring.try_push(numbered(13)));  // room again after the consumer read
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out.seq, 13u);
}

TEST(SpscRing, ConcurrentProducerAndConsumerLoseOnlyCountedRecordsAndNeverReorder) {
  constexpr std::uint64_t kRecords = 1'000'000;
  SpscRing<Numbered> ring(64);  // small: full and empty both happen many times
  std::uint64_t produced_ok = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kRecords; ++i)
      if (ring.try_push(numbered(i))) ++produced_ok;
  });
  std::uint64_t received = 0, last = 0, torn = 0, reordered = 0;
  bool first = true;
  Numbered out{};
  auto drain = [&] {
    while (ring.try_pop(out)) {
      if (out.check != numbered(out.seq).check) ++torn;
      if (!first && out.seq <= last) ++reordered;
      first = false;
      last = out.seq;
      ++received;
    }
  };
  while (ring.pushed() + ring.dropped() < kRecords) drain();
  producer.join();
  drain();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(reordered, 0u);
  EXPECT_EQ(received, produced_ok);
  EXPECT_EQ(received + ring.dropped(), kRecords);  // every record was delivered or counted
  EXPECT_GT(received, 0u);
}

TEST(SpscRing, TheLiveSampleRecordFitsTheRing) {
  static_assert(std::is_trivially_copyable_v<LiveSample>);
  SpscRing<LiveSample> ring(2);
  LiveSample s;
  s.set_controller("sfrbfnc");
  s.k = 7;
  s.total[4] = -2.5;
  ASSERT_TRUE(ring.try_push(s));
  LiveSample out;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out.controller_name(), "sfrbfnc");
  EXPECT_EQ(out.k, 7u);
  EXPECT_EQ(out.total[4], -2.5);
}

}  // namespace
}  // namespace armbench::telemetry
