// Returns 3: the ctest is WILL_FAIL, so it passes only if a non-zero exit code crosses semihosting
// to the host (a runner that always reports 0 would make every M4 test meaningless).
#include <cstdio>

int main() {
  std::printf("returning 3\n");
  return 3;
}
