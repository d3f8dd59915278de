// Linux composition roots: a violated contract prints where and aborts (a core dump is the
// useful artefact on a Linux vehicle computer and in tests).
#include <cstdio>
#include <cstdlib>

#include "hal/assert.hpp"

extern "C" void rvp_assert_failed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "%s:%d: RVP_ASSERT(%s) failed\n", file, line, expr);
  std::abort();
}
