// The real-time side of armbench-rt --telemetry allocates nothing: LiveFeed::push() (what the loop
// calls every cycle, hw/src/live_feed.hpp) into an empty, a filling and a full ring, and the
// consumer's try_pop(). Its own executable: it replaces the global operator new to count.
#include <gtest/gtest.h>

#include <array>

#include "../support/counting_new.hpp"
#include "live_feed.hpp"

namespace armbench::hw {
namespace {

TEST(FeedNoAllocation, CountingAllocatorSeesAllocations) {
  std::array<double, 100>* v = nullptr;
  EXPECT_EQ(allocations_during([&] { v = new std::array<double, 100>(); }), 1);
  delete v;
}

TEST(FeedNoAllocation, PushIntoEmptyFillingAndFullRingAndPopAllocateNothing) {
  SampleRing ring(16);  // allocated here, before counting: as armbench-rt does before the loop
  LiveFeed feed;
  feed.ring = &ring;
  feed.head.set_controller("sfrbfnc");
  const telemetry::Joints ref{1, 2, 3, 4, 5, 6}, u{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const std::array<double, 6> measured{1, 1, 1, 1, 1, 1};
  telemetry::LiveSample out;
  bool popped = false;
  EXPECT_EQ(allocations_during([&] {
              for (std::size_t k = 0; k < 40; ++k) feed.push(k, 0.005 * k, ref, measured, u, u, u);  // 24 dropped
              popped = ring.try_pop(out);
            }),
            0);
  EXPECT_EQ(ring.dropped(), 24u);
  ASSERT_TRUE(popped);
  EXPECT_EQ(out.k, 0u);
  EXPECT_EQ(out.controller_name(), "sfrbfnc");
  EXPECT_EQ(out.position[5], 1.0);
  EXPECT_EQ(out.reference[2], 3.0);
}

TEST(FeedNoAllocation, WithoutARingPushDoesNothing) {
  LiveFeed feed;
  const telemetry::Joints j{};
  EXPECT_EQ(allocations_during([&] { feed.push(0, 0.0, j, std::array<double, 6>{}, j, j, j); }), 0);
}

}  // namespace
}  // namespace armbench::hw
