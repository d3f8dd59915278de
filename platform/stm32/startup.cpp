// Cortex-M4F reset path: vector table, FPU enable, .data copy, .bss clear, C++ constructors, main.
//
// Runs before anything else on the core, so it relies on nothing: no stack-hungry code, no FPU
// instruction before CPACR is written (the FPU is off after reset; the first VFP instruction
// would take a UsageFault), and no library call before .data/.bss exist.
#include <cstdint>
#include <cstdlib>

#include "platform/stm32/semihosting.hpp"

extern "C" {
// Linker-script symbols (ld/sections.ld).
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
void __libc_init_array(void);
int main(void);
void Reset_Handler(void);
void Fault_Handler(void);
void Default_Handler(void);
// Overridable handlers: a firmware that uses a timer or CAN defines the strong symbol.
void SysTick_Handler(void) __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler(void) __attribute__((weak, alias("Default_Handler")));
void SVC_Handler(void) __attribute__((weak, alias("Default_Handler")));
void Irq_Handler(void) __attribute__((weak, alias("Default_Handler")));
}

namespace {
constexpr uintptr_t kCpacrAddr = 0xE000ED88u;  // Coprocessor Access Control Register
constexpr uint32_t kCp10Cp11Full = 0xFu << 20;
// Fault status codes reported to the host, so a crash in a test image fails the test loudly.
constexpr int kExitFault = 0xF0;
constexpr int kExitUnexpectedIrq = 0xF1;
}  // namespace

extern "C" void Fault_Handler(void) { rvp::platform::stm32::semihost_exit(kExitFault); }
extern "C" void Default_Handler(void) { rvp::platform::stm32::semihost_exit(kExitUnexpectedIrq); }

extern "C" void Reset_Handler(void) {
  *reinterpret_cast<volatile uint32_t*>(kCpacrAddr) |= kCp10Cp11Full;
  __asm volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  rvp::platform::stm32::semihost_init_stdio();
  __libc_init_array();
  // exit() flushes stdio and runs destructors; rdimon's _exit hands the code to the host.
  std::exit(main());
}

// 16 core exceptions + external interrupts. The external ones all point at Irq_Handler; board
// code that needs a specific IRQ (e.g. a timer) installs it via the board's vector slot in a
// later change. mps2-an386 and STM32F427 both have < 100 external lines.
using Handler = void (*)(void);
constexpr int kExternalIrqs = 96;
struct VectorTable {
  const void* initial_sp;
  Handler core[15];
  Handler external[kExternalIrqs];
};

extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable g_vector_table = {
    &_estack,
    {Reset_Handler, Fault_Handler /*NMI*/, Fault_Handler /*HardFault*/, Fault_Handler /*MemManage*/,
     Fault_Handler /*BusFault*/, Fault_Handler /*UsageFault*/, nullptr, nullptr, nullptr, nullptr,
     SVC_Handler, Fault_Handler /*DebugMon*/, nullptr, PendSV_Handler, SysTick_Handler},
    {
#define RVP_IRQ8 Irq_Handler, Irq_Handler, Irq_Handler, Irq_Handler, Irq_Handler, Irq_Handler, Irq_Handler, Irq_Handler
        RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8,
        RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8, RVP_IRQ8,
#undef RVP_IRQ8
    }};
