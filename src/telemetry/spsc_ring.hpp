#pragma once
// A single-producer single-consumer lock-free ring of fixed-size records: how armbench-rt's
// real-time loop hands its samples to the telemetry thread without allocating, locking or
// making a system call.
//
// Inputs : capacity (rounded up to a power of two; the storage is allocated and touched by the
//          constructor, never afterwards); try_push() from exactly one thread (the producer),
//          try_pop() from exactly one other thread (the consumer).
// Outputs: try_push() copies the record in, or, when the ring is full, drops it, counts it and
//          returns false: the producer never waits for the consumer. try_pop() copies the oldest
//          record out, in the order pushed, or returns false when the ring is empty.
// Memory order: head_ (next slot to write) is stored only by the producer with release after the
//          slot is written; tail_ (next slot to read) only by the consumer with release after the
//          slot is read; each side acquires the other's index. Each side caches the other's index
//          and reloads it only when the cache says full (producer) or empty (consumer), so a
//          push or pop touches one shared cache line in the common case.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <type_traits>

namespace armbench::telemetry {

template <class T>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "records are copied by value into preallocated slots");
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "the real-time side must not lock");

 public:
  explicit SpscRing(std::size_t capacity) : mask_(round_up_pow2(capacity) - 1), slots_(new T[mask_ + 1]()) {}

  std::size_t capacity() const noexcept { return mask_ + 1; }

  /// Producer only. False (and counted) when the ring is full; never blocks.
  bool try_push(const T& record) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - producer_.tail_cache > mask_) {
      producer_.tail_cache = tail_.load(std::memory_order_acquire);
      if (head - producer_.tail_cache > mask_) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[head & mask_] = record;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only. False when the ring is empty.
  bool try_pop(T& out) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == consumer_.head_cache) {
      consumer_.head_cache = head_.load(std::memory_order_acquire);
      if (tail == consumer_.head_cache) return false;
    }
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Records dropped because the ring was full (any thread; a snapshot).
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  /// Records accepted so far (any thread; a snapshot).
  std::uint64_t pushed() const noexcept { return head_.load(std::memory_order_relaxed); }

 private:
  static std::size_t round_up_pow2(std::size_t n) {
    if (n == 0 || n > (std::size_t{1} << 40)) throw std::invalid_argument("SpscRing: capacity must be in 1..2^40");
    std::size_t p = 1;
    while (p < n) p <<= 1;
    return p;
  }

  struct alignas(64) ProducerSide {
    std::uint64_t tail_cache = 0;
  };
  struct alignas(64) ConsumerSide {
    std::uint64_t head_cache = 0;
  };

  const std::size_t mask_;
  const std::unique_ptr<T[]> slots_;
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  alignas(64) std::atomic<std::uint64_t> dropped_{0};  // written by the producer only
  ProducerSide producer_;
  ConsumerSide consumer_;
};

}  // namespace armbench::telemetry
