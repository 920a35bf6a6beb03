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

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// The replacement allocation functions pair malloc with free by design; GCC's
// -Wmismatched-new-delete cannot see that and warns inside them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t al) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace armbench::control;
using namespace armbench::control::test_support;

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
  // The counter works (otherwise the test below could not fail).
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::array<double, 100>();
  g_counting = false;
  delete v;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(NoAllocation, UpdateAllocatesNothingForEveryKind) {
  for (ControllerKind kind : kAllKinds) {
    ControllerConfig cfg = config_for(kind);
    cfg.sofc.reward_delay = kind == ControllerKind::Sofc ? 3 : 0;
    auto c = make_controller(cfg);
    std::array<double, 6> r{}, y{}, u{}, fz{}, nw{};
    g_allocations = 0;
    g_counting = true;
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
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << to_string(kind);
  }
}
