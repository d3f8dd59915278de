// rvp::Status: the one closed set of errors used across hal/, core/, storage/ and platform/.
// Fallible calls return [[nodiscard]] Status; calls that cannot fail by contract return values.
#pragma once
#include <cstdint>

namespace rvp {

enum class Status : uint8_t {
  kOk = 0,
  kInvalidArgument,  // caller broke a documented precondition that is checked at run time
  kNoSpace,          // a bounded buffer or the medium is full
  kIoError,          // the device reported a failure
  kCorrupt,          // bytes failed a magic/CRC/length check
  kPowerLost,        // a (simulated) power cut ended the operation
  kTimeout,          // the operation did not complete in its deadline
  kNotFound,         // no such record / name / key
  kUnsupported,      // valid request this build or device cannot serve
};

constexpr bool ok(Status s) noexcept { return s == Status::kOk; }

constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid argument";
    case Status::kNoSpace: return "no space";
    case Status::kIoError: return "I/O error";
    case Status::kCorrupt: return "corrupt";
    case Status::kPowerLost: return "power lost";
    case Status::kTimeout: return "timeout";
    case Status::kNotFound: return "not found";
    case Status::kUnsupported: return "unsupported";
  }
  return "?";
}

}  // namespace rvp
