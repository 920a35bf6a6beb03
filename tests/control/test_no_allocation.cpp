// update() allocates nothing: this executable replaces the global operator new/delete with
// counting versions and counts while update() runs, for every controller kind, including
// rejected (faulty) samples and the reset() between cycles.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include "control/controller_factory.hpp"
#include "controller_fixtures.hpp"

#include "../support/counting_new.hpp"

using namespace armbench::control;
using namespace armbench::control::test_support;

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
  // The counter works (otherwise the test below could not fail).
  std::array<double, 100>* v = nullptr;
  EXPECT_EQ(allocations_during([&] { v = new std::array<double, 100>(); }), 1);
  delete v;
}

TEST(NoAllocation, UpdateAllocatesNothingForEveryKind) {
  for (ControllerKind kind : kAllKinds) {
    ControllerConfig cfg = config_for(kind);
    cfg.sofc.reward_delay = kind == ControllerKind::Sofc ? 3 : 0;
    auto c = make_controller(cfg);
    std::array<double, 6> r{}, y{}, u{}, fz{}, nw{};
    const long allocations = allocations_during([&] {
      for (int cycle = 0; cycle < 2; ++cycle) {
        c->reset();
        for (std::int64_t k = 0; k < 1500; ++k) {
          stream_sample(k, r, y);
          if (k == 700) y[2] = std::numeric_limits<double>::quiet_NaN();
          if (k == 900) r[1] += 100.0;
          c->update(k, r, y, u);
          c->last_command_parts(fz, nw);
          (void)c->fault();
          c->clear_fault();
        }
      }
    });
    EXPECT_EQ(allocations, 0) << to_string(kind);
  }
}
