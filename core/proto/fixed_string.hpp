// FixedString<N>: a bounded string for log records (parameter names, mode names, build ids).
//
// Holds up to N printable-ASCII characters (0x20..0x7E) inline, no terminator needed. Trivially
// copyable and trivially default-constructible (records travel through the ring buffer by value
// and sit in unions), so, like every record struct, it must be value-initialised:
// `FixedString<16> s{};` is the empty string; a default-initialised one holds indeterminate bytes.
// Printable ASCII only, because a proto3 `string` must be valid UTF-8 or libprotobuf refuses to
// parse it: restricting the alphabet at assignment makes every encoded record decodable.
// Footprint: N + 1 bytes.
//
// Complexity O(N) for assign, O(1) otherwise / Allocates no / Callable from any context.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace rvp::core::pb {

template <size_t N>
class FixedString {
  static_assert(N > 0 && N <= 255, "length is stored in one byte");

 public:
  static constexpr size_t kCapacity = N;

  // Copies `n` chars. kInvalidArgument (and the string becomes empty) if n > N or any char is
  // outside 0x20..0x7E.
  [[nodiscard]] Status assign(const char* s, size_t n) noexcept {
    len_ = 0;
    if (n > N || (n != 0 && s == nullptr)) {
      return Status::kInvalidArgument;
    }
    for (size_t i = 0; i < n; ++i) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (c < 0x20U || c > 0x7EU) {
        return Status::kInvalidArgument;
      }
      chars_[i] = s[i];
    }
    len_ = static_cast<uint8_t>(n);
    return Status::kOk;
  }

  // NUL-terminated source; reads at most N + 1 chars of it.
  [[nodiscard]] Status assign(const char* s) noexcept {
    size_t n = 0;
    if (s != nullptr) {
      while (n <= N && s[n] != '\0') {
        ++n;
      }
    }
    return assign(s, n);
  }

  void clear() noexcept { len_ = 0; }
  size_t size() const noexcept { return len_; }
  bool empty() const noexcept { return len_ == 0; }
  const char* data() const noexcept { return chars_; }  // not NUL-terminated

 private:
  // No default member initialisers: they would make the type non-trivial (see top).
  char chars_[N];
  uint8_t len_;
};

}  // namespace rvp::core::pb
