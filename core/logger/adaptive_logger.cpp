#include "core/logger/adaptive_logger.hpp"

#include "core/build_info.hpp"
#include "core/proto/log_encoder.hpp"

namespace rvp::core {
namespace {

constexpr uint32_t kSlotBytes = RingRecord::kMaxPayloadBytes;

uint32_t histogram_bin(float alpha) noexcept {
  const auto bin = static_cast<int32_t>(alpha * static_cast<float>(kAlphaHistogramBins));
  if (bin < 0) {
    return 0;
  }
  return bin >= static_cast<int32_t>(kAlphaHistogramBins) ? kAlphaHistogramBins - 1u : static_cast<uint32_t>(bin);
}

}  // namespace

AdaptiveLogger::AdaptiveLogger(LoggerRing& ring, const LoggerModel& model, const AdaptiveLoggerConfig& cfg) noexcept
    : ring_(ring),
      model_(model),
      cfg_(cfg),
      observer_(model_, cfg.loop_rate_hz),
      state_schedule_(cfg.loop_rate_hz, cfg.state_rate_mhz) {
  RVP_ASSERT(model.vehicle == pb::VehicleType::kQuad || model.vehicle == pb::VehicleType::kRover);
  RVP_ASSERT(cfg.loop_rate_hz > 0u);
}

bool AdaptiveLogger::push(Lane lane, pb::RecordKind kind, uint64_t t_us, const uint8_t* bytes, uint32_t size) noexcept {
  const auto k = static_cast<uint8_t>(kind);
  if (ring_.try_push(lane, k, t_us, bytes, static_cast<uint16_t>(size))) {
    bump(pushed_[k]);
    return true;
  }
  bump(refused_[k]);
  return false;
}

template <class Record>
bool AdaptiveLogger::encode_and_push(Lane lane, pb::RecordKind kind, uint64_t t_us, const Record& r) noexcept {
  uint8_t buf[kSlotBytes];
  pb::Writer w(buf, kSlotBytes);
  // Every record the logger builds fits a slot (sizes checked where they can vary: Boot strings,
  // RawSensors split); a failure here is a programming error, not a runtime condition.
  const Status st = pb::encode(r, w, pb::Form::kLogRecord);
  RVP_ASSERT(st == Status::kOk);
  return st == Status::kOk && push(lane, kind, t_us, buf, static_cast<uint32_t>(w.size()));
}

void AdaptiveLogger::begin(uint64_t t_us) noexcept {
  if (begun_) {
    return;
  }
  begun_ = true;
  pb::BootRecord b{};
  b.format_version = pb::kLogFormatVersion;
  b.vehicle = model_.vehicle;
  b.model_id = model_.model_id;
  b.model_digest = model_.coeff_digest;
  b.loop_rate_hz = cfg_.loop_rate_hz;
  b.state_rate_hz = static_cast<float>(cfg_.state_rate_mhz) / 1000.0f;
  const char* build = cfg_.firmware_build != nullptr ? cfg_.firmware_build : firmware_build();
  size_t n = 0;
  while (n < pb::kFirmwareBuildChars && build[n] != '\0') {
    ++n;
  }
  (void)b.firmware_build.assign(build, n);
  b.boot_id = cfg_.boot_id;
  b.t_us = t_us;
  // Shorten the build string until the record fits a ring slot (only very long ids need it).
  while (pb::encoded_size(b, pb::Form::kLogRecord) > kSlotBytes && n > 0u) {
    --n;
    (void)b.firmware_build.assign(build, n);
  }
  encode_and_push(Lane::kEvent, pb::RecordKind::kBoot, t_us, b);
}

void AdaptiveLogger::on_event(const Event& e) noexcept {
  begin(e.t_us);
  pb::EventRecord r;
  const uint32_t fixed = make_event_record(e, model_.vehicle, &r);
  if (fixed != 0u) {
    nonfinite_event_.store(nonfinite_event_.load(std::memory_order_relaxed) + fixed, std::memory_order_relaxed);
  }
  encode_and_push(Lane::kEvent, pb::RecordKind::kEvent, e.t_us, r);
}

void AdaptiveLogger::note_fresh(const SensorFrame& raw) noexcept {
  fresh_since_raw_.gps = fresh_since_raw_.gps || raw.gps.fresh;
  fresh_since_raw_.baro = fresh_since_raw_.baro || raw.baro.fresh;
  fresh_since_raw_.mag = fresh_since_raw_.mag || raw.mag.fresh;
  fresh_since_raw_.range = fresh_since_raw_.range || raw.range.fresh;
}

bool AdaptiveLogger::log_disturbance(uint64_t t_us, const DisturbanceEstimate& d, float alpha) noexcept {
  pb::DisturbanceRecord r{};
  r.t_us = t_us;
  for (int i = 0; i < 3; ++i) {
    r.lin_accel_ned_mps2[i] = d.lin_accel_ned_mps2[i];
    r.ang_accel_body_radps2[i] = d.ang_accel_body_radps2[i];
  }
  r.alpha = alpha;
  r.rate_hz = alpha * static_cast<float>(cfg_.loop_rate_hz);
  if (cfg_.log_pred_err) {
    r.pred_err_count = static_cast<uint8_t>(pb::kPredErrCount);
    for (uint32_t i = 0; i < pb::kPredErrCount; ++i) {
      r.pred_err[i] = d.pred_err[i];
    }
  }
  return encode_and_push(Lane::kBulk, pb::RecordKind::kDisturbance, t_us, r);
}

void AdaptiveLogger::log_raw_sensors(uint64_t t_us, const SensorFrame& raw) noexcept {
  pb::RawSensorsRecord full = make_raw_sensors_record(t_us, raw, fresh_since_raw_);
  // The IMU as its mean since the last logged record (imu_interval_mean.hpp): the integral the
  // estimator saw, not one reading of the interval.
  imu_mean_.write_mean(full.gyro_body_radps, full.accel_body_mps2);
  // A slow sensor stays "new since the last logged record" until a record carrying it reaches
  // the ring: one refused while the writer stalls must not take the reading's freshness with it.
  if (pb::encoded_size(full, pb::Form::kLogRecord) <= kSlotBytes) {
    if (encode_and_push(Lane::kBulk, pb::RecordKind::kRawSensors, t_us, full)) {
      imu_mean_.restart();
      fresh_since_raw_ = RawSensorsParts{};
    }
    return;
  }
  bump(raw_splits_);
  pb::RawSensorsRecord a = full;
  a.has_mag = false;
  a.has_range = false;
  pb::RawSensorsRecord b = full;
  b.has_gps = false;
  b.has_baro = false;
  const bool pushed_a = encode_and_push(Lane::kBulk, pb::RecordKind::kRawSensors, t_us, a);
  const bool pushed_b = encode_and_push(Lane::kBulk, pb::RecordKind::kRawSensors, t_us, b);
  if (pushed_a || pushed_b) {  // both halves carry the same IMU mean
    imu_mean_.restart();
  }
  if (pushed_a) {
    fresh_since_raw_.gps = false;
    fresh_since_raw_.baro = false;
  }
  if (pushed_b) {
    fresh_since_raw_.mag = false;
    fresh_since_raw_.range = false;
  }
}

void AdaptiveLogger::tick(uint64_t t_us, const SensorFrame& raw, const VehicleState& s,
                          const ActuatorCommand& u) noexcept {
  begin(t_us);
  bump(ticks_);
  const bool raw_ok = all_finite(raw);
  if (raw_ok) {
    note_fresh(raw);
    imu_mean_.add(raw.imu);
  } else {
    bump(nonfinite_raw_);
  }
  const bool state_ok = all_finite(s) && all_finite(u);
  if (!state_ok) {
    bump(nonfinite_state_);
    observer_.reset();  // the next finite tick starts a fresh history
  }
  const bool state_due = state_schedule_.step();  // keeps the schedule even on a skipped tick
  if (state_ok) {
    const DisturbanceEstimate d = observer_.update(s, u);
    if (d.valid) {
      float alpha = adaptive_alpha(d.pred_err, model_.e_max);
      if (alpha < cfg_.alpha_min) {
        alpha = cfg_.alpha_min;
      }
      alpha_last_ = alpha;
      if (alpha > alpha_max_) {
        alpha_max_ = alpha;
      }
      bump(alpha_hist_[histogram_bin(alpha)]);
      // d^ is finite here: finite inputs through finite coefficients; a NaN coefficient would
      // give alpha = 1 from the pred_err check and is caught by the guard below.
      const bool finite_d = is_finite(d.lin_accel_ned_mps2[0]) && is_finite(d.lin_accel_ned_mps2[1]) &&
                            is_finite(d.lin_accel_ned_mps2[2]) && is_finite(d.ang_accel_body_radps2[0]) &&
                            is_finite(d.ang_accel_body_radps2[1]) && is_finite(d.ang_accel_body_radps2[2]);
      bool pred_finite = true;
      for (float e : d.pred_err) {
        pred_finite = pred_finite && is_finite(e);
      }
      if (phase_.step(alpha) && finite_d && (pred_finite || !cfg_.log_pred_err)) {
        // Only a record that reached the ring is what the replayer holds from now on
        // (step_deviation.hpp); a refused one leaves the held d^ and the mean running, so alpha
        // keeps asking for a sample while the writer is stalled.
        if (log_disturbance(t_us, d, alpha)) {
          observer_.hold(d);
        }
        if (cfg_.log_raw_sensors && !cfg_.raw_sensors_with_state && raw_ok) {
          log_raw_sensors(t_us, raw);
        }
      }
    }
    if (state_due) {
      if (encode_and_push(Lane::kState, pb::RecordKind::kState, t_us, make_state_record(t_us, s))) {
        observer_.anchor();  // the replayer synchronises to this record (step_deviation.hpp)
      }
      if (cfg_.log_raw_sensors && cfg_.raw_sensors_with_state && raw_ok) {
        log_raw_sensors(t_us, raw);
      }
    }
  }
  (void)ring_.flush_gap();
}

AdaptiveLoggerDiagnostics AdaptiveLogger::diagnostics() const noexcept {
  AdaptiveLoggerDiagnostics d{};
  d.ticks = ticks_.load(std::memory_order_relaxed);
  for (uint32_t k = 0; k < kRingKindCount; ++k) {
    d.pushed[k] = pushed_[k].load(std::memory_order_relaxed);
    d.refused[k] = refused_[k].load(std::memory_order_relaxed);
  }
  d.nonfinite_state_ticks = nonfinite_state_.load(std::memory_order_relaxed);
  d.nonfinite_raw_ticks = nonfinite_raw_.load(std::memory_order_relaxed);
  d.nonfinite_event_values = nonfinite_event_.load(std::memory_order_relaxed);
  d.raw_splits = raw_splits_.load(std::memory_order_relaxed);
  for (uint32_t b = 0; b < kAlphaHistogramBins; ++b) {
    d.alpha_histogram[b] = alpha_hist_[b].load(std::memory_order_relaxed);
  }
  d.alpha_max = alpha_max_;  // producer-written float: exact only from the control context
  d.alpha_last = alpha_last_;
  d.ring = ring_.diagnostics();
  return d;
}

// 672: the ShadowPrediction (a VehicleState) and the running mean of d^ added ~84 B to the 504 B
// (M4) of before, the model-aided rates (observed_rates.hpp) and the IMU interval mean
// (imu_interval_mean.hpp) ~56 B more; the M4 logger total stays < 16 KiB
// (platform/stm32/firmware/README.md).
static_assert(sizeof(AdaptiveLogger) <= 672, "AdaptiveLogger RAM budget (excluding the ring)");
static_assert(pb::kMaxFramedStateBytes <= RingRecord::kMaxPayloadBytes, "State fits a ring slot");
static_assert(pb::kMaxFramedDisturbanceBytes <= RingRecord::kMaxPayloadBytes, "Disturbance fits a slot");
static_assert(pb::kMaxFramedEventBytes <= RingRecord::kMaxPayloadBytes, "Event fits a ring slot");
static_assert(pb::kMaxFramedGapBytes <= RingRecord::kMaxPayloadBytes, "Gap fits a ring slot");

}  // namespace rvp::core
