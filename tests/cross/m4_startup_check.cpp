// Checks what the Cortex-M4F start-up promises before main: .data copied from flash, .bss zeroed,
// static constructors run, FPU enabled (a float op would fault otherwise), stdout via semihosting.
// Exit code 0 = all good; the failing check's number otherwise.
#include <cstdint>
#include <cstdio>

namespace {
volatile uint32_t g_data_word = 0xC0FFEE11u;  // .data
volatile uint32_t g_bss_words[64];             // .bss

struct ConstructedAtStartup {
  ConstructedAtStartup() : value(0x5A5A5A5Au) {}
  volatile uint32_t value;
};
ConstructedAtStartup g_constructed;

volatile float g_a = 1.5f, g_b = 2.25f;
}  // namespace

int main() {
  if (g_data_word != 0xC0FFEE11u) return 1;
  for (uint32_t i = 0; i < 64; ++i) {
    if (g_bss_words[i] != 0u) return 2;
  }
  if (g_constructed.value != 0x5A5A5A5Au) return 3;
  const float product = g_a * g_b;  // VFP instruction: would UsageFault with the FPU off
  if (!(product > 3.37f && product < 3.38f)) return 4;
  std::printf("m4 startup ok\n");
  return 0;
}
