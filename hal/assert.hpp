// RVP_ASSERT: contract violations. Always on (tests run with asserts; on target a violated
// contract must reach a safe state, not continue with corrupt data).
//
// Every executable's composition root links exactly one definition of rvp_assert_failed:
// platform/linux (prints and aborts) or platform/stm32 (records the fault, semihosting exit).
// A missing definition is a link error by design.
#pragma once

extern "C" [[noreturn]] void rvp_assert_failed(const char* file, int line, const char* expr) noexcept;

#define RVP_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : rvp_assert_failed(__FILE__, __LINE__, #cond))
