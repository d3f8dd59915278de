// The Linux firmware build in hardware-in-the-loop playback: the same source runs natively on
// x86-64 and as the Cortex-A7 build under qemu-arm.
//   Control thread (ControlThread, SCHED_FIFO when permitted), every --period-us: next HIL frame
//     from the prefetch queue -> its recorded commands -> CopterAutopilot::update ->
//     AdaptiveLogger::tick -> LoggerRing (core/hil/hil_control_tick.hpp, as the M4's ISR).
//   Writer thread (the main thread): reads sensors.bin / hil_inputs.bin ahead into the queue and
//     runs the lockstep LogWriter step of each finished tick (core/hil/hil_thread_step.hpp, as
//     the M4's thread mode) into a LogStore on a FileBlockDevice. Not the free-running
//     WriterThread: how many records one step drains would then depend on scheduling, and with
//     it which records commit together — the bytes of the log.
// Determinism: core/hil/hil_lockstep.hpp; the log equals the one `rvplayer fly` wrote for the
// same run and the M4 image's. The log file is truncated at exit to the sectors written
// (platform/hil/erased_tail_device.hpp), the image rvplayer fly writes.
// usage: hil_firmware_linux [--in DIR] [--log FILE] [--period-us N]
//   DIR holds sensors.bin + hil_inputs.bin (default .); FILE default DIR/onboard.rvlog;
//   N default 2500 (400 Hz); 0 = as fast as the lockstep allows (tests).
// Exit code: 0 done; 1 bad input; 2 storage failure; 3 command stream inconsistent; 4 usage.
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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
#include "platform/linux/control_thread.hpp"
#include "platform/linux/file_block_device.hpp"
#include "platform/linux/file_byte_source.hpp"
#include "platform/linux/monotonic_clock.hpp"

namespace {

using rvp::Status;
using namespace rvp::core;
using namespace rvp::platform::linux_os;

constexpr uint32_t kLoopHz = hil::kHilPlaybackRateHz;
constexpr uint32_t kMaxStoreBufferSectors = 8;
using Feed = hil::HilFeed<32, 64>;
using Pipeline = rvp::platform::hil::HilLogPipeline<kMaxStoreBufferSectors>;

struct Options {
  std::string in_dir = ".";
  std::string log_path;
  uint64_t period_us = 1000000u / kLoopHz;
};

// Everything the control thread touches (counters are read by main only after join()).
struct ControlContext {
  Feed* feed;
  hil::HilVehicle* vehicle;
  hil::HilLockstep* lock;
  uint64_t period_us;
  std::atomic<bool> stop;
  uint32_t skipped_periods;  // writer not yet done with the previous tick
  uint32_t starved_periods;  // no frame prefetched yet
  Status command_status;
};

void control_loop(void* p) noexcept {
  ControlContext& c = *static_cast<ControlContext*>(p);
  MonotonicClock clock;
  uint64_t next_us = clock.now_us();
  while (!c.stop.load(std::memory_order_acquire)) {
    hil::HilTickStamps stamps{};
    const hil::HilPeriod r = hil::hil_control_tick(*c.feed, *c.vehicle, *c.lock, &c.command_status,
                                                   [] { return 0u; }, &stamps);
    if (r == hil::HilPeriod::kWriterBehind) {
      ++c.skipped_periods;
    } else if (r == hil::HilPeriod::kStarved) {
      ++c.starved_periods;
    }
    const uint64_t now_us = clock.now_us();
    if (c.period_us == 0u) {
      if (r != hil::HilPeriod::kTicked) sleep_until_us(now_us + 20u);  // let the writer run
      continue;
    }
    next_us += c.period_us;
    if (next_us + c.period_us < now_us) next_us = now_us;  // overran: drop the missed periods
    sleep_until_us(next_us);
  }
}

int fail(const char* what, Status st, int code) {
  std::fprintf(stderr, "hil_firmware_linux: %s: %s\n", what, rvp::to_string(st));
  return code;
}

bool parse_args(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--in") == 0 && has_value) {
      o->in_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--log") == 0 && has_value) {
      o->log_path = argv[++i];
    } else if (std::strcmp(argv[i], "--period-us") == 0 && has_value) {
      char* end = nullptr;
      o->period_us = std::strtoull(argv[++i], &end, 10);
      if (end == nullptr || *end != '\0') return false;
    } else {
      return false;
    }
  }
  if (o->log_path.empty()) o->log_path = o->in_dir + "/onboard.rvlog";
  return true;
}

// Static storage, as on the M4: nothing of the pipeline lives on the heap.
LoggerRing g_ring;
hil::HilLockstep g_lock;

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse_args(argc, argv, &opt)) {
    std::fprintf(stderr, "usage: hil_firmware_linux [--in DIR] [--log FILE] [--period-us N]\n");
    return 4;
  }
  static FileByteSource sensors_src;
  static FileByteSource inputs_src;
  if (!ok(sensors_src.open((opt.in_dir + "/sensors.bin").c_str()))) return fail("sensors.bin", Status::kIoError, 1);
  if (!ok(inputs_src.open((opt.in_dir + "/hil_inputs.bin").c_str()))) return fail("hil_inputs.bin", Status::kIoError, 1);
  static hil::SensorStreamReader sensors(sensors_src);
  static hil::HilInputsReader inputs(inputs_src);
  const char* what = "";
  Status st = hil::open_hil_inputs(sensors, inputs, &what);
  if (!ok(st)) return fail(what, st, 1);
  const hil::HilConfig& cfg = inputs.config();

  // A fresh medium every run: the log must not depend on what a previous run left in the file.
  (void)::unlink(opt.log_path.c_str());
  static FileBlockDevice dev;
  st = dev.open(opt.log_path.c_str(), cfg.medium.sectors, cfg.medium.preferred_write_sectors);
  if (!ok(st)) return fail(opt.log_path.c_str(), st, 2);
  static rvp::platform::hil::ErasedTailDevice card(dev);
  static Pipeline pipeline(card, g_ring, cfg);
  if (!ok(pipeline.mount_status())) return fail("mount", pipeline.mount_status(), 2);
  hil::HilWriterClock& writer_clock = pipeline.clock();
  rvp::storage::LogWriter<LoggerRing>& writer = pipeline.writer();
  static Feed feed(sensors, inputs);
  static ControlContext ctx{&feed, &pipeline.vehicle(), &g_lock, opt.period_us, {false}, 0u, 0u, Status::kOk};

  Status feed_st = feed.fill();
  ControlThread control;
  if (!ok(control.start(&control_loop, &ctx))) return fail("control thread", Status::kIoError, 2);
  const uint64_t idle_sleep_us = opt.period_us / 8u < 20u ? 20u : opt.period_us / 8u;
  MonotonicClock clock;
  hil::HilThreadState s = hil::HilThreadState::kBusy;
  for (;;) {
    s = hil::hil_thread_step(feed, &feed_st, g_lock, writer_clock, writer);
    if (s == hil::HilThreadState::kBusy) continue;
    if (s != hil::HilThreadState::kIdle) break;
    sleep_until_us(clock.now_us() + idle_sleep_us);
  }
  ctx.stop.store(true, std::memory_order_release);
  control.join();
  if (s == hil::HilThreadState::kInputError) return fail("HIL input", feed_st, 1);
  const Status flush_st = hil::hil_writer_finish(writer);
  dev.close();
  if (!ok(flush_st)) return fail("flush", flush_st, 2);
  const off_t image_bytes = static_cast<off_t>(card.written_sectors()) * static_cast<off_t>(rvp::hal::BlockDevice::kSectorBytes);
  if (::truncate(opt.log_path.c_str(), image_bytes) != 0) return fail("truncate", Status::kIoError, 2);
  if (!ok(ctx.command_status)) return fail("HIL commands", ctx.command_status, 3);

  const auto ld = pipeline.logger().diagnostics();
  const auto wd = writer.diagnostics();
  std::printf("hil_firmware_linux: ticks %lu records_stored %lu gaps %lu ring_drops_event %lu skipped_periods %lu "
              "starved_periods %lu realtime %d\n",
              static_cast<unsigned long>(ld.ticks), static_cast<unsigned long>(wd.records_stored),
              static_cast<unsigned long>(wd.gaps_stored), static_cast<unsigned long>(ld.ring.lanes[1].dropped),
              static_cast<unsigned long>(ctx.skipped_periods), static_cast<unsigned long>(ctx.starved_periods),
              control.realtime() ? 1 : 0);
  return 0;
}
