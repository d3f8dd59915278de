// The Cortex-M4F firmware image in hardware-in-the-loop playback (QEMU mps2-an386, semihosting):
//   SysTick ISR at 400 Hz (control context): next HIL frame from the prefetch queue -> its
//     recorded commands -> CopterAutopilot::update -> AdaptiveLogger::tick -> LoggerRing.
//   Thread mode (main loop): reads sensors.bin / hil_inputs.bin ahead into the queue
//     (semihosting only here, never in the ISR), runs the LogWriter step of each finished tick
//     into a LogStore on a SemihostBlockDevice (onboard.rvlog, erased tail), sleeps in WFI.
// Determinism: core/hil/hil_lockstep.hpp — the ISR skips a period until the writer has stepped
// for the previous tick, so what is logged never depends on timing; the log equals the one
// `rvplayer fly` wrote for the same run. Files are in the current directory of qemu-system-arm.
// Exit code: 0 done; 1 bad input; 2 storage failure; 3 command stream inconsistent.
// Prints (semihosting console) per-tick cost of autopilot and logger in processor clocks
// (SysTick current-value deltas; under `-icount shift=0` one clock count = 40 instructions,
// see the benchmark notes in platform/stm32/firmware/README.md).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <new>

#include "core/control/copter_autopilot.hpp"
#include "core/hil/hil_control_tick.hpp"
#include "core/hil/hil_feed.hpp"
#include "core/hil/hil_inputs_open.hpp"
#include "core/hil/hil_lockstep.hpp"
#include "core/hil/hil_thread_step.hpp"
#include "core/hil/hil_vehicle.hpp"
#include "core/logger/adaptive_logger.hpp"
#include "platform/hil/erased_tail_device.hpp"
#include "platform/hil/hil_log_pipeline.hpp"
#include "platform/stm32/boards/mps2_an386/board.hpp"
#include "platform/stm32/semihost_block_device.hpp"
#include "platform/stm32/semihost_file.hpp"
#include "platform/stm32/systick.hpp"

namespace {

using rvp::Status;
using namespace rvp::core;
using namespace rvp::platform::stm32;
using Board = boards::Mps2An386;

constexpr uint32_t kLoopHz = hil::kHilPlaybackRateHz;
// The recorded medium's buffer must not exceed it (the pipeline refuses); the default of rvplayer
// fly (core/hil/hil_config.hpp, 4 sectors = 2 KiB, trade-off documented there).
constexpr uint32_t kMaxStoreBufferSectors = hil::HilLogMedium{}.store_buffer_sectors;
using Feed = hil::HilFeed<32, 64>;
using Pipeline = rvp::platform::hil::HilLogPipeline<kMaxStoreBufferSectors>;

// Cost statistics of the control ISR, in processor clocks (SysTick counts).
struct CostStats {
  uint64_t sum = 0;
  uint32_t max = 0;
  uint32_t n = 0;
  void add(uint32_t c) noexcept {
    sum += c;
    n += 1u;
    if (c > max) max = c;
  }
};

// Everything the ISR touches, built in main() once the configuration is known.
struct ControlContext {
  Feed* feed;
  hil::HilVehicle* vehicle;
  hil::HilLockstep* lock;
  CostStats autopilot_cost;
  CostStats logger_cost;
  uint32_t skipped_periods;  // writer not yet done with the previous tick
  uint32_t starved_periods;  // no frame prefetched yet
  Status command_status;
};

// Static storage (no heap): constant-initialised, so no constructors or atexit run for them.
LoggerRing g_ring;
hil::HilLockstep g_lock;
std::atomic<ControlContext*> g_ctx{nullptr};

void control_tick(ControlContext& c) noexcept {
  hil::HilTickStamps t{};
  const hil::HilPeriod p = hil::hil_control_tick(*c.feed, *c.vehicle, *c.lock, &c.command_status,
                                                 [] { return SysTick::current_value(); }, &t);
  if (p == hil::HilPeriod::kWriterBehind) {
    ++c.skipped_periods;
  } else if (p == hil::HilPeriod::kStarved) {
    ++c.starved_periods;
  } else {
    c.autopilot_cost.add(SysTick::elapsed(t.before_autopilot, t.before_logger));
    c.logger_cost.add(SysTick::elapsed(t.before_logger, t.after_logger));
  }
}

int fail(const char* what, Status st, int code) {
  std::printf("hil_firmware_m4: %s: %s\n", what, rvp::to_string(st));
  return code;
}

void print_cost(const char* what, const CostStats& s) {
  const uint32_t mean = s.n != 0u ? static_cast<uint32_t>(s.sum / s.n) : 0u;
  std::printf("%s_clocks mean %lu max %lu ticks %lu\n", what, static_cast<unsigned long>(mean),
              static_cast<unsigned long>(s.max), static_cast<unsigned long>(s.n));
}

}  // namespace

extern "C" void SysTick_Handler(void) {
  ControlContext* c = g_ctx.load(std::memory_order_acquire);
  if (c != nullptr) control_tick(*c);
}

int main() {
  SemihostFile sensors_file;
  SemihostFile inputs_file;
  if (!ok(sensors_file.open("sensors.bin", SemihostFile::Mode::kReadBinary))) return fail("sensors.bin", Status::kIoError, 1);
  if (!ok(inputs_file.open("hil_inputs.bin", SemihostFile::Mode::kReadBinary))) return fail("hil_inputs.bin", Status::kIoError, 1);
  static SemihostByteSource<4096> sensors_src(sensors_file);
  static SemihostByteSource<1024> inputs_src(inputs_file);
  hil::SensorStreamReader sensors(sensors_src);
  hil::HilInputsReader inputs(inputs_src);
  const char* what = "";
  Status st = hil::open_hil_inputs(sensors, inputs, &what);
  if (!ok(st)) return fail(what, st, 1);
  const hil::HilConfig& cfg = inputs.config();

  static SemihostBlockDevice dev;
  st = dev.open("onboard.rvlog", cfg.medium.sectors, cfg.medium.preferred_write_sectors);
  if (!ok(st)) return fail("onboard.rvlog", st, 2);
  static rvp::platform::hil::ErasedTailDevice card(dev);
  static Pipeline pipeline(card, g_ring, cfg);
  if (!ok(pipeline.mount_status())) return fail("mount", pipeline.mount_status(), 2);
  hil::HilWriterClock& writer_clock = pipeline.clock();
  rvp::storage::LogWriter<LoggerRing>& writer = pipeline.writer();
  static Feed feed(sensors, inputs);
  static ControlContext ctx{&feed, &pipeline.vehicle(), &g_lock, {}, {}, 0u, 0u, Status::kOk};

  Status feed_st = feed.fill();
  g_ctx.store(&ctx, std::memory_order_release);
  SysTick::start(Board::kCoreClockHz / kLoopHz - 1u);
  for (;;) {
    const hil::HilThreadState s = hil::hil_thread_step(feed, &feed_st, g_lock, writer_clock, writer);
    if (s == hil::HilThreadState::kBusy) continue;
    if (s != hil::HilThreadState::kIdle) break;
    wait_for_interrupt();  // woken by the next SysTick at the latest
  }
  SysTick::stop();
  g_ctx.store(nullptr, std::memory_order_release);
  if (feed_st != Status::kOk && feed_st != Status::kNotFound) return fail("HIL input", feed_st, 1);
  const Status flush_st = hil::hil_writer_finish(writer);
  dev.close();
  if (!ok(ctx.command_status)) return fail("HIL commands", ctx.command_status, 3);
  if (!ok(flush_st)) return fail("flush", flush_st, 2);

  const auto ld = pipeline.logger().diagnostics();
  const auto wd = writer.diagnostics();
  std::printf("hil_firmware_m4: ticks %lu records_stored %lu gaps %lu ring_drops_event %lu skipped_periods %lu starved_periods %lu\n",
              static_cast<unsigned long>(ld.ticks), static_cast<unsigned long>(wd.records_stored),
              static_cast<unsigned long>(wd.gaps_stored), static_cast<unsigned long>(ld.ring.lanes[1].dropped),
              static_cast<unsigned long>(ctx.skipped_periods), static_cast<unsigned long>(ctx.starved_periods));
  print_cost("autopilot", ctx.autopilot_cost);
  print_cost("logger", ctx.logger_cost);
  std::printf("logger_ram_bytes ring %lu logger %lu writer %lu store %lu store_buffer %lu\n",
              static_cast<unsigned long>(sizeof(LoggerRing)), static_cast<unsigned long>(Pipeline::kLoggerBytes),
              static_cast<unsigned long>(Pipeline::kWriterBytes), static_cast<unsigned long>(Pipeline::kStoreBytes),
              static_cast<unsigned long>(Pipeline::kBufferBytes));
  return 0;
}
