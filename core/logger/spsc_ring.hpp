// SpscRing<T, N> — bounded, lock-free, wait-free single-producer / single-consumer FIFO.
//
// Purpose: hand records from the 400 Hz control context (producer: timer ISR on the M4,
// SCHED_FIFO thread on Linux) to the log writer (consumer: thread mode / low-priority thread).
// The producer never blocks and never spins: try_push() returns false when the ring is full and
// the caller counts the drop (PriorityRing does; STYLE.md §14).
//
// Limits: N is a power of two, 2 <= N <= 2^30; all N slots are usable. T may be non-trivial
// (constructed in place, destroyed on pop or when the ring is destroyed).
// RAM: the index block + N slots, where the index block is 4 x kDestructiveInterferenceBytes
//      (256 B on x86-64 / Cortex-A) or, on M-profile targets (no padding), 5 words rounded up to
//      alignof(T) (24 B for the logger's RingRecord); kSpscIndexBytes<T> below is that block and
//      sizeof(SpscRing<T, N>) == kSpscIndexBytes<T> + N * sizeof(T) for sizeof(T) % 64 == 0 types
//      (checked by static_assert at the instantiation in priority_ring.hpp and by the tests).
//
// ---------------------------------------------------------------------------------------------
// Memory-order contract (read this before touching the code)
// ---------------------------------------------------------------------------------------------
// Indices are free-running uint32_t counters (they wrap modulo 2^32; since N divides 2^32 the slot
// is `index & (N - 1)` and the occupancy is the unsigned difference `write - read`, in [0, N]).
//
//   write_idx_       written ONLY by the producer; read by the consumer.
//   read_idx_cache_  producer-private copy of read_idx_ (never touched by the consumer).
//   read_idx_        written ONLY by the consumer; read by the producer.
//   write_idx_cache_ consumer-private copy of write_idx_ (never touched by the producer).
//   high_water_      written ONLY by the consumer (relaxed), read by anyone (relaxed).
//
// Producer (try_push / try_emplace / can_push):
//   P1 load write_idx_  relaxed   — its own index, nobody else writes it.
//   P2 if the cached copy says full: load read_idx_ acquire. Pairs with C4: once the producer
//      sees read index r, the consumer's destruction of / reads from slots < r happened-before,
//      so the producer may construct into those slots.
//   P3 construct T in slot (write & (N-1)).
//   P4 store write_idx_ = write + 1  release. Pairs with C2: the slot contents written in P3
//      are visible to a consumer that observes the new index.
// Consumer (front / pop / try_pop):
//   C1 load read_idx_  relaxed   — its own index.
//   C2 if the cached copy says empty: load write_idx_ acquire (pairs with P4).
//   C3 read / move from / destroy T in slot (read & (N-1)).
//   C4 store read_idx_ = read + 1  release (pairs with P2).
//
// Guaranteed: FIFO order; every element pushed is popped exactly once (or destroyed with the
// ring); neither side ever waits for the other; on the M4 (single core) the same argument holds
// with the ISR as producer — each side's index is a single aligned 32-bit store, atomic on ARMv7-M.
// NOT guaranteed: size_approx() is a snapshot that may be stale by the time it returns;
// high_water() is the largest occupancy the consumer observed when it refreshed its copy of the
// producer's index (a lower bound of the true peak). A second producer or a second consumer is
// undefined behaviour (a data race on the cached copies and on the slots) — not detected.
// The destructor must not run concurrently with either side.
//
// Padding: each of the four index words sits on its own kDestructiveInterferenceBytes block so
// that the producer's writes do not invalidate the consumer's private cache line and vice versa
// (STYLE.md §13). The size is chosen per target in ONE place, below: 64 B on x86-64 and
// Cortex-A (A7 L1 lines are 64 B and the part may be multi-core); no padding on M-profile ARM —
// the Cortex-M4F has no data cache, and on any Cortex-M the producer (ISR) and the consumer
// (thread mode) share one core, so there is no coherence traffic to avoid. The padding cost
// 4 x 240 B in the M4 logger ring, which the 16 KiB logger RAM budget (issue 5) cannot afford.
// Layout does not affect behaviour: the memory-order contract above is the same on every target.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

#include "hal/assert.hpp"

namespace rvp::core {

// Destructive-interference size (see "Padding" above) — the one per-target choice. Not
// std::hardware_destructive_interference_size: GCC warns that it varies with -mtune, and it is 64
// on arm-none-eabi too, which is exactly the M4 waste this avoids.
#if defined(__ARM_ARCH_PROFILE) && (__ARM_ARCH_PROFILE == 'M')
inline constexpr std::size_t kDestructiveInterferenceBytes = 4;  // Cortex-M: no padding
#else
inline constexpr std::size_t kDestructiveInterferenceBytes = 64;  // x86-64, Cortex-A7
#endif
// Alignment that keeps T's own requirement and adds the target's padding.
template <class T>
inline constexpr std::size_t kPaddedAlign =
    alignof(T) > kDestructiveInterferenceBytes ? alignof(T) : kDestructiveInterferenceBytes;

namespace detail {

// Typed, correctly aligned raw storage for one T without casts; T lives only between push and
// pop. The trivially destructible variant keeps the whole ring trivially destructible, so a
// static ring on the M4 needs neither a static constructor nor an atexit destructor.
template <class T, bool kTrivial = std::is_trivially_destructible_v<T>>
union SpscSlot {
  constexpr SpscSlot() noexcept : unused() {}
  char unused;
  T value;
};
template <class T>
union SpscSlot<T, false> {
  constexpr SpscSlot() noexcept : unused() {}
  ~SpscSlot() {}
  char unused;
  T value;
};

template <class T, uint32_t N>
class SpscRingCore {
  static_assert(N >= 2 && (N & (N - 1u)) == 0u, "SpscRing: N must be a power of two >= 2");
  static_assert(N <= (1u << 30), "SpscRing: N too large");
  static_assert(std::atomic<uint32_t>::is_always_lock_free, "SpscRing needs lock-free 32-bit atomics");
  static_assert(std::is_nothrow_destructible_v<T>, "SpscRing: T must be nothrow destructible");

 public:
  using value_type = T;
  static constexpr uint32_t kCapacity = N;

  constexpr SpscRingCore() noexcept = default;
  SpscRingCore(const SpscRingCore&) = delete;
  SpscRingCore& operator=(const SpscRingCore&) = delete;

  static constexpr uint32_t capacity() noexcept { return N; }

  // ---- producer side -------------------------------------------------------------------------

  // True if a push would succeed now. Refreshes the producer's copy of the read index when the
  // cached copy says full. A later push by the same producer is then guaranteed to succeed (the
  // consumer only ever frees slots).
  // Complexity O(1). Allocates no. Blocks no. Callable from: the producer only.
  bool can_push() noexcept {
    const uint32_t w = write_idx_.load(std::memory_order_relaxed);  // P1
    if (w - read_idx_cache_ == N) {
      read_idx_cache_ = read_idx_.load(std::memory_order_acquire);  // P2
      if (w - read_idx_cache_ == N) {
        return false;
      }
    }
    return true;
  }

  // Constructs T(args...) in the next slot; false (nothing constructed) when full.
  // Complexity O(1) + T's constructor. Allocates no. Blocks no. Callable from: the producer only.
  template <class... Args>
  bool try_emplace(Args&&... args) noexcept(std::is_nothrow_constructible_v<T, Args&&...>) {
    if (!can_push()) {
      return false;
    }
    const uint32_t w = write_idx_.load(std::memory_order_relaxed);
    ::new (static_cast<void*>(&slots_[w & kMask].value)) T(std::forward<Args>(args)...);  // P3
    write_idx_.store(w + 1u, std::memory_order_release);                               // P4
    return true;
  }

  bool try_push(const T& v) noexcept(std::is_nothrow_copy_constructible_v<T>) { return try_emplace(v); }
  bool try_push(T&& v) noexcept(std::is_nothrow_move_constructible_v<T>) { return try_emplace(std::move(v)); }

  // Default-initialises T in the next slot, lets fill(T&) write it in place, then publishes it.
  // Saves a copy of large records in the control context. fill must not throw.
  // Complexity O(1) + fill. Allocates no. Blocks no. Callable from: the producer only.
  template <class Fill>
  bool try_push_with(Fill&& fill) noexcept {
    if (!can_push()) {
      return false;
    }
    const uint32_t w = write_idx_.load(std::memory_order_relaxed);
    T* p = ::new (static_cast<void*>(&slots_[w & kMask].value)) T;  // P3 (default-init)
    fill(*p);
    write_idx_.store(w + 1u, std::memory_order_release);  // P4
    return true;
  }

  // ---- consumer side -------------------------------------------------------------------------

  // The oldest element, or nullptr when empty. Stays valid until pop().
  // Complexity O(1). Allocates no. Blocks no. Callable from: the consumer only.
  T* front() noexcept {
    const uint32_t r = read_idx_.load(std::memory_order_relaxed);  // C1
    if (r == write_idx_cache_) {
      write_idx_cache_ = write_idx_.load(std::memory_order_acquire);  // C2
      if (r == write_idx_cache_) {
        return nullptr;
      }
      const uint32_t seen = write_idx_cache_ - r;
      if (seen > high_water_.load(std::memory_order_relaxed)) {
        high_water_.store(seen, std::memory_order_relaxed);
      }
    }
    return &slots_[r & kMask].value;  // C3
  }

  // Destroys the oldest element. Precondition: front() returned non-null since the last pop().
  // Complexity O(1) + ~T. Allocates no. Blocks no. Callable from: the consumer only.
  void pop() noexcept {
    const uint32_t r = read_idx_.load(std::memory_order_relaxed);
    RVP_ASSERT(r != write_idx_cache_);
    slots_[r & kMask].value.~T();                        // C3
    read_idx_.store(r + 1u, std::memory_order_release);  // C4
  }

  // Moves the oldest element into out; false when empty.
  // Complexity O(1). Allocates no. Blocks no. Callable from: the consumer only.
  bool try_pop(T& out) noexcept(std::is_nothrow_move_assignable_v<T>) {
    T* p = front();
    if (p == nullptr) {
      return false;
    }
    out = std::move(*p);
    pop();
    return true;
  }

  // ---- either side (diagnostics) -------------------------------------------------------------

  // Snapshot of the occupancy in [0, N]; stale as soon as it returns (see contract).
  // Complexity O(1). Allocates no. Blocks no. Callable from: any context.
  uint32_t size_approx() const noexcept {
    const uint32_t r = read_idx_.load(std::memory_order_acquire);   // read first: w >= r then
    const uint32_t w = write_idx_.load(std::memory_order_acquire);
    const uint32_t n = w - r;
    return n > N ? N : n;
  }

  // Largest occupancy the consumer has observed; monotonic. Callable from: any context.
  uint32_t high_water() const noexcept { return high_water_.load(std::memory_order_relaxed); }

 protected:
  // Destroys the elements still queued (non-trivial T only). Not concurrent with either side.
  void destroy_all() noexcept {
    const uint32_t w = write_idx_.load(std::memory_order_acquire);
    for (uint32_t r = read_idx_.load(std::memory_order_relaxed); r != w; ++r) {
      slots_[r & kMask].value.~T();
    }
  }

 private:
  static constexpr uint32_t kMask = N - 1u;
  using Slot = SpscSlot<T>;

  alignas(kPaddedAlign<uint32_t>) std::atomic<uint32_t> write_idx_{0};  // producer writes
  alignas(kPaddedAlign<uint32_t>) uint32_t read_idx_cache_{0};          // producer-private
  alignas(kPaddedAlign<uint32_t>) std::atomic<uint32_t> read_idx_{0};   // consumer writes
  alignas(kPaddedAlign<uint32_t>) uint32_t write_idx_cache_{0};         // consumer-private
  std::atomic<uint32_t> high_water_{0};                                 // consumer writes
  alignas(kPaddedAlign<Slot>) Slot slots_[N];
};

}  // namespace detail

// Bytes in front of the slots (the index block) for element type T, on this target.
// Three padded words, then write_idx_cache_ + high_water_ (8 B), rounded up to the slot alignment.
template <class T>
inline constexpr std::size_t kSpscIndexBytes =
    (3u * kPaddedAlign<uint32_t> + 2u * sizeof(uint32_t) + kPaddedAlign<T> - 1u) / kPaddedAlign<T> * kPaddedAlign<T>;

// The ring. For trivially destructible T it is trivially destructible itself; otherwise its
// destructor destroys the elements still queued (must not run concurrently with either side).
template <class T, uint32_t N, bool kTrivialDtor = std::is_trivially_destructible_v<T>>
class SpscRing : public detail::SpscRingCore<T, N> {
 public:
  constexpr SpscRing() noexcept = default;
};

template <class T, uint32_t N>
class SpscRing<T, N, false> : public detail::SpscRingCore<T, N> {
 public:
  constexpr SpscRing() noexcept = default;
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;
  ~SpscRing() { this->destroy_all(); }
};

}  // namespace rvp::core
