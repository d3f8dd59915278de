// AdaptiveLogger: the on-board demand-driven logger of paper §III-B (DESIGN.md §3, step 2).
//
// Per control tick, tick(t_us, raw, s, u):
//   1. non-finite guard: a tick whose s or u has a NaN/inf logs nothing model-related, is
//      counted, and resets the shadow model (NaN never reaches the log); raw sensor readings
//      with a NaN/inf are not logged that tick (counted);
//   2. DisturbanceObserver: d^ (Eq. 3, averaged since the last Disturbance record) and E^i(t),
//      the drift (against the observed state: model-aided body rates, observed_rates.hpp) of the
//      prediction the replayer would make since its last synchronisation —
//      model + the last LOGGED d^ (zero-order hold), re-anchored at every Disturbance and State
//      record (our reading of Eq. 4-5: core/logger/step_deviation.hpp ShadowPrediction — the
//      same code sysid profiles E_max with);
//   3. alpha(t) by Eq. 5 with the model's E_max; PhaseAccumulator: due when sum(alpha) crosses 1;
//   4. when due: a Disturbance record into the bulk lane; if the ring took it, the observer
//      then holds that d^ (a refused record is not what the replayer holds);
//   5. a State record at the base rate (default 2 Hz, exact integer schedule, first tick
//      included) into the state lane; if the ring took it, the shadow re-anchors there;
//   4/5. a RawSensors record (the IMU as its mean over the ticks since the last logged RawSensors
//      record — core/logger/imu_interval_mean.hpp — and each slow sensor that has a new reading
//      since then) into the bulk lane with every Disturbance record, or with every State
//      record when cfg.raw_sensors_with_state (paper §III-B: sensor measurements at the low
//      regular rate);
//   6. ring.flush_gap(), so a congestion episode's gap record is published once lanes drain.
// on_event(e) (EventSink; wire it as the autopilot's sink, or tee to it) pushes every discrete
// event into the event lane, unconditionally: events are never rate-limited or filtered; only
// exceeding the ring's event budget could drop one, and that would be counted and gap-recorded.
// begin(t_us) pushes the Boot record (vehicle, model id + coefficient digest, loop rate, base
// rate, firmware build, boot id) into the event lane; tick()/on_event() before begin() begin
// implicitly at their t_us.
//
// Records are encoded with core/proto in pb::Form::kLogRecord (the LogStore adds the varint
// length: the store's record items are then exactly the framed stream of proto/SPEC.md).
// Ring kinds are pb::RecordKind values. A RawSensors record that would exceed a ring slot
// (112 B; all four slow sensors fresh together) is split into two records with the same t_us:
// {IMU, GPS, baro} and {IMU, mag, rangefinder}.
//
// Composition (rvplayer fly = host_tools/fieldsim/onboard_log_sink.*, and the firmware images):
//   LoggerRing ring;  StaticLogStore<N> store(dev, cfg);  store.mount();
//   AdaptiveLoggerConfig c; c.boot_id = store.diagnostics().boot_id;
//   AdaptiveLogger logger(ring, model, c);  autopilot.set_event_sink(&logger);
//   storage::LogWriter<LoggerRing> writer(ring, store, clock, &encode_gap_record, nullptr);
//   logger.begin(t0);  per tick: u = autopilot.update(frame); logger.tick(t, frame, est, u);
//   writer task: writer.step() repeatedly; shutdown: writer.flush().
// Byte-identical logs across targets need the same call sequence AND the same writer schedule:
// rvplayer fly runs exactly one writer.step() after every tick, with the writer's clock reading
// that tick's t_us, and one flush() at the end (HIL playback should do the same), and the same
// firmware_build string in the Boot record (it names the target by default; override it in
// cfg.firmware_build for a cross-target comparison).
//
// Calling context: tick(), on_event(), begin() — the control context only (ISR on the M4,
// SCHED_FIFO thread on Linux), the ring's single producer. diagnostics() — any context (relaxed
// snapshot). Lock-free, allocation-free, no exceptions, float32, core/math only.
// Complexity: tick() O(1): one model derivative, 12 divisions, <= 3 record encodes of <= 112 B
// (about 2x the bytes for the measuring pass) and memcpy into the ring. Worst-case tick cost and
// RAM (measured, see `rvplayer eval log-size` / tests): host x86-64 median ~1-3 us per tick at
// alpha = 1 (all three records); RAM: sizeof(AdaptiveLogger) <= 672 B (static_assert in the .cpp)
// plus the LoggerRing (13 056 B on x86-64/A7, 12 016 B on the M4: no cache-line padding there,
// spsc_ring.hpp); the M4 logger total with writer, store and its 4-sector buffer is measured in
// platform/stm32/firmware/README.md (16 KiB budget); stack < 400 B.
#pragma once
#include <atomic>
#include <cstdint>

#include "core/control/event.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/logger/disturbance_observer.hpp"
#include "core/logger/imu_interval_mean.hpp"
#include "core/logger/logger_model.hpp"
#include "core/logger/priority_ring.hpp"
#include "core/logger/rate_policy.hpp"
#include "core/logger/record_builder.hpp"

namespace rvp::core {

struct AdaptiveLoggerConfig {
  uint32_t loop_rate_hz = 400;     // f_m: 400 quad, 50 rover
  // Base State-record rate in millihertz (2 Hz). sysid profiles E_max with shadow anchors at
  // kDefaultStateRateMhz: another rate here makes alpha relative to a different horizon.
  uint32_t state_rate_mhz = kDefaultStateRateMhz;
  float alpha_min = 0.0f;          // floor of alpha (0: paper behaviour)
  bool log_raw_sensors = true;     // RawSensors records at all
  // Where they go: false = with every Disturbance record (issue 5 wording), true = with every
  // State record at the base rate (paper §III-B: "state information including ... sensor
  // measurements ... with a much lower but regular frequency"). See `rvplayer eval log-size`.
  bool raw_sensors_with_state = false;
  bool log_pred_err = false;       // the 12 E^i in each Disturbance record (+49 B)
  uint64_t boot_id = 0;            // the store's boot id (LogStore::diagnostics().boot_id)
  const char* firmware_build = nullptr;  // nullptr: core::firmware_build()
};

inline constexpr uint32_t kAlphaHistogramBins = 10;  // [0,0.1) ... [0.9,1.0]

struct AdaptiveLoggerDiagnostics {
  uint32_t ticks;
  uint32_t pushed[kRingKindCount];   // records accepted by the ring, by pb::RecordKind
  uint32_t refused[kRingKindCount];  // records the ring dropped (also in its gap records)
  uint32_t nonfinite_state_ticks;    // ticks whose s or u had a NaN/inf (nothing model-based logged)
  uint32_t nonfinite_raw_ticks;      // ticks whose raw readings had a NaN/inf (RawSensors skipped)
  uint32_t nonfinite_event_values;   // event floats sanitised
  uint32_t raw_splits;               // RawSensors records split in two
  uint32_t alpha_histogram[kAlphaHistogramBins];  // alpha of every valid tick
  float alpha_max;
  float alpha_last;
  PriorityRingDiagnostics ring;      // lane high water, drops, gaps
};

class AdaptiveLogger final : public EventSink {
 public:
  // `ring` and `model` must outlive the logger. model.vehicle must be kQuad or kRover.
  AdaptiveLogger(LoggerRing& ring, const LoggerModel& model, const AdaptiveLoggerConfig& cfg) noexcept;
  AdaptiveLogger(const AdaptiveLogger&) = delete;
  AdaptiveLogger& operator=(const AdaptiveLogger&) = delete;

  // Pushes the Boot record once (later calls do nothing). Complexity O(1). Callable from: control.
  void begin(uint64_t t_us) noexcept;

  // One control tick (see the header comment). Complexity O(1). Allocates no. Blocks no.
  // Callable from: the control context only.
  void tick(uint64_t t_us, const SensorFrame& raw, const VehicleState& s, const ActuatorCommand& u) noexcept;

  // EventSink: every event into the event lane. Complexity O(1). Callable from: control context.
  void on_event(const Event& e) noexcept override;

  // Relaxed snapshot. Complexity O(kRingKindCount). Callable from: any context.
  AdaptiveLoggerDiagnostics diagnostics() const noexcept;

  float alpha() const noexcept { return alpha_last_; }
  const AdaptiveLoggerConfig& config() const noexcept { return cfg_; }

 private:
  // True when the ring accepted the record.
  bool push(Lane lane, pb::RecordKind kind, uint64_t t_us, const uint8_t* bytes, uint32_t size) noexcept;
  template <class Record>
  bool encode_and_push(Lane lane, pb::RecordKind kind, uint64_t t_us, const Record& r) noexcept;
  bool log_disturbance(uint64_t t_us, const DisturbanceEstimate& d, float alpha) noexcept;
  void log_raw_sensors(uint64_t t_us, const SensorFrame& raw) noexcept;
  void note_fresh(const SensorFrame& raw) noexcept;
  static void bump(std::atomic<uint32_t>& c) noexcept {
    c.store(c.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);  // single writer
  }

  LoggerRing& ring_;
  LoggerModel model_;
  AdaptiveLoggerConfig cfg_;
  DisturbanceObserver observer_;
  PhaseAccumulator phase_;
  FixedRateSchedule state_schedule_;
  RawSensorsParts fresh_since_raw_{};
  ImuIntervalMean imu_mean_;  // IMU readings since the last logged RawSensors record
  bool begun_ = false;
  float alpha_last_ = 0.0f;
  float alpha_max_ = 0.0f;
  std::atomic<uint32_t> ticks_{0};
  std::atomic<uint32_t> pushed_[kRingKindCount]{};
  std::atomic<uint32_t> refused_[kRingKindCount]{};
  std::atomic<uint32_t> nonfinite_state_{0};
  std::atomic<uint32_t> nonfinite_raw_{0};
  std::atomic<uint32_t> nonfinite_event_{0};
  std::atomic<uint32_t> raw_splits_{0};
  std::atomic<uint32_t> alpha_hist_[kAlphaHistogramBins]{};
};

}  // namespace rvp::core
