#include "host_tools/replay/replayer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

#include "core/math/basic.hpp"
#include "host_tools/fieldsim/autopilot_port.hpp"
#include "host_tools/fieldsim/planned_path.hpp"
#include "host_tools/fieldsim/truth_state.hpp"
#include "host_tools/replay/controller_variant.hpp"
#include "host_tools/replay/recorded_sensors.hpp"
#include "host_tools/replay/sensor_synthesiser.hpp"
#include "host_tools/replay/virtual_vehicle.hpp"
#include "host_tools/replay/whatif_semantics.hpp"

namespace rvp::replay {
namespace {

struct Scheduled {
  const ReplayEvent* event;
  int index;  // into input.events, -1 injected
};

// FNV-1a over 32-bit words (the trace is floats): a bit-exact fingerprint at a quarter of the
// byte-wise cost, which matters at 400 Hz x thousands of replays.
template <typename T>
uint64_t fnv_words(uint64_t h, const T& v) {
  static_assert(sizeof(T) % 4 == 0, "word-sized payload");
  uint32_t w[sizeof(T) / 4];
  std::memcpy(w, &v, sizeof(T));
  for (const uint32_t x : w) {
    h ^= x;
    h *= 0x100000001b3ULL;
  }
  return h;
}

rvp::fieldsim::TruthState as_truth(const rvp::core::VehicleState& s, float ground_d_m) {
  rvp::fieldsim::TruthState t;
  t.pos_ned_m = Eigen::Vector3d(s.pos_ned_m[0], s.pos_ned_m[1], s.pos_ned_m[2]);
  t.vel_ned_mps = Eigen::Vector3d(s.vel_ned_mps[0], s.vel_ned_mps[1], s.vel_ned_mps[2]);
  t.att_body_to_ned = rvp::fieldsim::quat_from_euler(s.euler_rad[0], s.euler_rad[1], s.euler_rad[2]);
  t.rates_body_radps = Eigen::Vector3d(s.rates_body_radps[0], s.rates_body_radps[1], s.rates_body_radps[2]);
  t.height_agl_m = static_cast<double>(ground_d_m - s.pos_ned_m[2]);
  return t;
}

SyncCorrection correction(size_t record_index, const rvp::core::VehicleState& rec,
                          const rvp::core::VehicleState& before) {
  SyncCorrection c;
  c.record_index = record_index;
  for (int i = 0; i < 3; ++i) {
    c.pos_ned_m[i] = rec.pos_ned_m[i] - before.pos_ned_m[i];
    c.vel_ned_mps[i] = rec.vel_ned_mps[i] - before.vel_ned_mps[i];
    c.euler_rad[i] = rvp::math::wrap_pi(rec.euler_rad[i] - before.euler_rad[i]);
    c.rates_body_radps[i] = rec.rates_body_radps[i] - before.rates_body_radps[i];
  }
  return c;
}

// The earliest time the policy's history departs from the recording by an event: its first
// disabled or injected event. Normal operation is judged only before it - after it a what-if
// vehicle is meant to differ (and, syncing by correction, does). Threshold, sensor and
// disturbance changes act from the start: their whole pre-accident part is judged.
uint64_t first_change_us(const ReplayInput& in, const ReplayPolicy& p) {
  uint64_t t = UINT64_MAX;
  for (int k : p.disabled_events) {
    if (k >= 0 && static_cast<size_t>(k) < in.events.size()) t = std::min(t, in.events[static_cast<size_t>(k)].t_us);
  }
  for (const ReplayEvent& e : p.injected_events) t = std::min(t, e.t_us);
  return t;
}

// Notes the first failsafe event the autopilot raises itself: the time a safety check acted.
class FailsafeWatch final : public rvp::core::EventSink {
 public:
  void on_event(const rvp::core::Event& e) noexcept override {
    if (first_us_ != UINT64_MAX) return;
    rvp::core::EventReason r = rvp::core::EventReason::kCommand;
    if (e.kind == rvp::core::EventKind::kModeChange) r = e.mode_change.reason;
    else if (e.kind == rvp::core::EventKind::kArm) r = e.arm.reason;
    else return;
    if (r == rvp::core::EventReason::kCrashCheck || r == rvp::core::EventReason::kThrustLoss ||
        r == rvp::core::EventReason::kGpsGlitch) {
      first_us_ = e.t_us;
    }
  }
  double first_s() const { return first_us_ == UINT64_MAX ? -1.0 : static_cast<double>(first_us_) * 1e-6; }

 private:
  uint64_t first_us_ = UINT64_MAX;
};

// One replay: owns every piece of mutable state (nothing is shared between replays).
class ReplayRun {
 public:
  ReplayRun(const ReplayInput& in, const ReplayPolicy& p, const ReplayOptions& o)
      : in_(in),
        p_(p),
        o_(o),
        rate_hz_(in.boot.loop_rate_hz),
        dt_s_(1.0f / static_cast<float>(in.boot.loop_rate_hz)),
        initial_(in.states.empty() ? rvp::core::VehicleState{} : in.states.front().state),
        vehicle_(in, initial_),
        synth_(in.synth, in.boot.loop_rate_hz),
        ap_(rvp::fieldsim::make_autopilot_port(in.boot.vehicle)),
        path_(in.accident.planned_mission),
        detector_(in.accident.definition, path_, static_cast<double>(in.boot.loop_rate_hz)),
        variant_(make_controller_variant(p.controller_variant)),
        by_correction_(syncs_by_correction(p)),
        calm_past_end_(by_correction_ && !holds_disturbance_past_end(in)),
        recorded_(in.raw_sensors) {
    schedule_events();
    ap_->set_event_sink(&failsafe_);
    recorded_t_end_us_ = in.accident.recorded_happened.value_or(false)
                             ? static_cast<uint64_t>(std::llround(in.accident.recorded_t_s * 1e6))
                             : in.t_end_us;
    match_end_us_ = std::min(recorded_t_end_us_, first_change_us(in, p));
  }

  ReplayOutcome run();  // once per ReplayRun (the outcome is moved out)

 private:
  void schedule_events();
  void start();
  void apply_events(uint64_t t_us);
  void apply(const Scheduled& s, uint64_t t_us);
  void sync_states(uint64_t t_us);
  bool apply_correction(size_t record_index);
  rvp::core::SensorFrame sensors(uint64_t tick, uint64_t t_us);
  const DisturbanceSample& disturbance(uint64_t t_us);
  bool recorded_resting(uint64_t t_us) const;
  bool recorded_armed_at(uint64_t t_us) const;  // the last recorded arm/disarm up to t_us
  static constexpr uint64_t kRestRecordAge_us = 1000000;  // two records at the default 2 Hz
  static constexpr float kRestHeight_m = 0.3f;   // estimate noise + gear compression
  static constexpr float kRestSpeed_mps = 0.3f;
  bool check_accident(double t_s);

  const ReplayInput& in_;
  const ReplayPolicy& p_;
  const ReplayOptions& o_;
  uint32_t rate_hz_;
  float dt_s_;
  rvp::core::VehicleState initial_;
  VirtualVehicle vehicle_;
  SensorSynthesiser synth_;
  std::unique_ptr<rvp::fieldsim::AutopilotPort> ap_;
  rvp::fieldsim::PlannedPath path_;
  rvp::fieldsim::AccidentDetector detector_;
  std::unique_ptr<ControllerVariant> variant_;
  bool by_correction_;
  bool calm_past_end_ = false;  // a what-if of a log that ends with its accident (whatif_semantics.hpp)
  size_t next_correction_ = 0;
  std::vector<Scheduled> schedule_;
  size_t next_event_ = 0;
  size_t next_state_ = 0;
  uint64_t state_count_ = 0;
  size_t next_dist_ = 0;
  DisturbanceSample zero_dist_{};
  RecordedSensors recorded_;
  bool synced_now_ = false;
  uint64_t recorded_t_end_us_ = 0;
  uint64_t match_end_us_ = 0;  // normal operation is compared with the recording up to here
  TraceErrorAccumulator pre_acc_;
  FailsafeWatch failsafe_;
  ReplayOutcome out_;
};

void ReplayRun::schedule_events() {
  for (size_t i = 0; i < in_.events.size(); ++i) schedule_.push_back({&in_.events[i], static_cast<int>(i)});
  for (const ReplayEvent& e : p_.injected_events) schedule_.push_back({&e, -1});
  // Recorded before injected at equal times; recorded in log order.
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const Scheduled& a, const Scheduled& b) { return a.event->t_us < b.event->t_us; });
}

void ReplayRun::start() {
  // The sensors' physics: offsets and latency as the calibration in effect at the first arming
  // found them (COMPASS_OFS_*, INS_ACCOFFS_*, GPS_DELAY_MS; SensorSynthesiser::set_param), from
  // the recorded events whatever the policy. A later or disabled calibration set changes what the
  // autopilot believes, not the sensor: had the synthesiser followed it, the autopilot's
  // correction would cancel it, and a tampered COMPASS_OFS_Y that flew the vehicle 49 m off its
  // track replayed as harmless.
  uint64_t t_arm_us = UINT64_MAX;
  for (const std::vector<ReplayEvent>* events : {&in_.events, &in_.autopilot_events}) {  // as recorded_armed_at
    for (const ReplayEvent& e : *events) {
      if (e.kind == ReplayEventKind::kArm && e.value > 0.5f) t_arm_us = std::min(t_arm_us, e.t_us);
    }
  }
  for (const Scheduled& s : schedule_) {
    if (s.index >= 0 && s.event->kind == ReplayEventKind::kParamSet && s.event->t_us <= t_arm_us) {
      synth_.set_param(s.event->name, s.event->value);
    }
  }
  for (const auto& [name, value] : p_.thresholds) {
    const rvp::Status st = ap_->set_param(name, value, 0);
    out_.events.push_back({0, -1, "threshold " + name,
                           st == rvp::Status::kOk ? "ok" : std::string("rejected: ") + rvp::to_string(st)});
  }
  if (variant_ != nullptr) {
    auto value_of = [this](const char* name, float def) {
      const auto it = p_.thresholds.find(name);
      return it == p_.thresholds.end() ? def : it->second;
    };
    variant_->start(*ap_, value_of("FS_CRASH_ANGLE", 30.0f), value_of("FS_CRASH_TIME", 2.0f));
  }
}

void ReplayRun::apply(const Scheduled& s, uint64_t t_us) {
  const ReplayEvent& e = *s.event;
  AppliedEvent a{t_us, s.index, describe(e), "ok"};
  if (s.index >= 0 && p_.disabled_events.count(s.index) != 0) {
    a.result = "disabled";
    out_.events.push_back(a);
    return;
  }
  rvp::Status st = rvp::Status::kOk;
  switch (e.kind) {
    case ReplayEventKind::kParamSet:
      if (p_.thresholds.count(e.name) != 0) {
        a.result = "overridden by policy";
        out_.events.push_back(a);
        return;
      }
      st = ap_->set_param(e.name, e.value, t_us);  // the sensors stay as start() made them
      break;
    case ReplayEventKind::kModeChange: st = ap_->set_mode(e.name, t_us); break;
    case ReplayEventKind::kArm: st = ap_->arm(e.value > 0.5f, t_us); break;
    case ReplayEventKind::kMissionUpload: ap_->load_mission(e.mission, t_us); break;
  }
  if (st != rvp::Status::kOk) a.result = std::string("rejected: ") + rvp::to_string(st);
  out_.events.push_back(a);
}

void ReplayRun::apply_events(uint64_t t_us) {
  // Due at this tick: t_e <= t (events between ticks land on the next tick, as on the vehicle,
  // whose control context handles a command at its next tick).
  while (next_event_ < schedule_.size() && schedule_[next_event_].event->t_us <= t_us) {
    apply(schedule_[next_event_++], t_us);
  }
}

void ReplayRun::sync_states(uint64_t t_us) {
  synced_now_ = false;
  while (next_state_ < in_.states.size() && in_.states[next_state_].t_us <= t_us) {
    const StateSample& rec = in_.states[next_state_++];
    if (rec.t_us <= match_end_us_ && state_count_ > 0) pre_acc_.add(vehicle_.state(), rec.state);
    if (p_.state_sync && state_count_ % static_cast<uint64_t>(p_.sync_every) == 0) {
      if (by_correction_) {
        synced_now_ = apply_correction(next_state_ - 1) || synced_now_;
      } else {
        out_.corrections.push_back(correction(next_state_ - 1, rec.state, vehicle_.state()));
        vehicle_.sync(rec.state);
        synced_now_ = true;
      }
    }
    ++state_count_;
  }
}

bool ReplayRun::apply_correction(size_t record_index) {
  const std::vector<SyncCorrection>& c = *o_.corrections;
  while (next_correction_ < c.size() && c[next_correction_].record_index < record_index) ++next_correction_;
  if (next_correction_ >= c.size() || c[next_correction_].record_index != record_index) return false;
  const SyncCorrection& k = c[next_correction_++];
  // A correction is the model's error of a vehicle in the recording's arming state. Once the
  // recorded vehicle was disarmed (a crash check, a landing) its corrections are a falling or
  // landed vehicle's; a what-if still armed takes none of them. Measured (attacks c02, seed 23):
  // the vanilla replay's check disarmed 0.15 s after the recording's, so one correction added
  // 4.6 m/s of sink and dragged the what-if without the defective update into the same crash.
  if (ap_->armed() && !recorded_armed_at(in_.states[record_index].t_us)) return false;
  vehicle_.correct(k);
  return true;
}

bool ReplayRun::recorded_armed_at(uint64_t t_us) const {
  bool armed = false;
  uint64_t last_us = 0;
  auto scan = [&](const std::vector<ReplayEvent>& events) {
    for (const ReplayEvent& e : events) {
      if (e.kind != ReplayEventKind::kArm || e.t_us > t_us || e.t_us < last_us) continue;
      last_us = e.t_us;
      armed = e.value > 0.5f;  // 1 arm, 0 disarm
    }
  };
  scan(in_.events);
  scan(in_.autopilot_events);
  return armed;
}

bool ReplayRun::recorded_resting(uint64_t t_us) const {
  // A recent state record (sync_states ran this tick) says the recorded vehicle sat on the
  // ground it started from, still. Without a recent record nothing is known: not resting.
  if (next_state_ == 0) return false;
  const StateSample& rec = in_.states[next_state_ - 1];
  if (t_us > rec.t_us + kRestRecordAge_us) return false;
  const rvp::core::VehicleState& s = rec.state;
  const float height_m = vehicle_.ground_d_m() - s.pos_ned_m[2];
  const float v2 = s.vel_ned_mps[0] * s.vel_ned_mps[0] + s.vel_ned_mps[1] * s.vel_ned_mps[1] +
                   s.vel_ned_mps[2] * s.vel_ned_mps[2];
  return height_m < kRestHeight_m && v2 < kRestSpeed_mps * kRestSpeed_mps;
}

const DisturbanceSample& ReplayRun::disturbance(uint64_t t_us) {
  while (next_dist_ < in_.disturbances.size() && in_.disturbances[next_dist_].t_us <= t_us) ++next_dist_;
  if (!p_.disturbances || next_dist_ == 0) return zero_dist_;
  if (calm_past_end_ && t_us > in_.t_end_us) return zero_dist_;
  // On the ground the observer's d^ is mostly the ground's reaction (the model has no ground).
  // The virtual vehicle models the ground itself, and a what-if vehicle still airborne when
  // the recorded one had landed must not be lifted by that reaction.
  if (in_.boot.vehicle == rvp::proto::VEHICLE_QUAD && !vehicle_.on_ground() && recorded_resting(t_us)) {
    return zero_dist_;
  }
  return in_.disturbances[next_dist_ - 1];
}

rvp::core::SensorFrame ReplayRun::sensors(uint64_t tick, uint64_t t_us) {
  rvp::core::SensorFrame f = synth_.synthesise(tick, t_us, vehicle_.state(), vehicle_.accel_ned_mps2());
  const rvp::core::SensorFrame& r = recorded_.at(t_us);
  const SensorSources& src = p_.sensors;
  using S = SensorSource;
  if (src.imu == S::kRecorded) f.imu = r.imu;
  if (src.imu == S::kOff) {
    f.imu = rvp::core::ImuSample{};
    f.imu.accel_body_mps2[2] = -rvp::core::model::kGravityMps2;
  }
  if (src.gps == S::kRecorded) f.gps = r.gps;
  if (src.gps == S::kOff) {
    f.gps.fresh = false;
    f.gps.has_fix = false;
    f.gps.num_sats = 0;
  }
  if (src.baro == S::kRecorded) f.baro = r.baro;
  if (src.baro == S::kOff) f.baro.fresh = false;
  if (src.mag == S::kRecorded) f.mag = r.mag;
  if (src.mag == S::kOff) f.mag.fresh = false;
  if (src.rangefinder == S::kRecorded) f.range = r.range;
  if (src.rangefinder == S::kOff) {
    f.range.fresh = false;
    f.range.healthy = false;
  }
  return f;
}

bool ReplayRun::check_accident(double t_s) {
  // Only a crash can happen under a crash-only definition: skip building the truth view (trig
  // per tick) until there is one.
  const rvp::proto::AccidentDefinition& def = in_.accident.definition;
  const bool state_criteria = def.max_deviation_m() > 0.0 || def.oscillation_deg() > 0.0 ||
                              (def.collision_contact_s() > 0.0 && vehicle_.contact_obstacle() >= 0);
  if (!state_criteria && !vehicle_.crash().crashed()) return false;
  const rvp::fieldsim::TruthState truth = as_truth(vehicle_.state(), vehicle_.ground_d_m());
  rvp::fieldsim::AccidentInputs a;
  a.t_s = t_s;
  a.truth = &truth;
  a.crash = &vehicle_.crash();
  a.on_mission = ap_->armed() && !ap_->progress().complete;
  a.contact_obstacle = vehicle_.contact_obstacle();
  a.contact_s = vehicle_.contact_s();
  return detector_.update(a);
}

ReplayOutcome ReplayRun::run() {
  out_.policy = to_string(p_);
  out_.policy_hash = hash(p_);
  const uint64_t t_stop_us = in_.t_end_us + static_cast<uint64_t>(std::llround(o_.extra_s * 1e6));
  // Ticks on the loop grid from 0 (the vehicle's), starting at the log's first record.
  const uint64_t tick0 = in_.t_start_us * rate_hz_ / 1000000ULL;
  const uint64_t n_ticks = t_stop_us * rate_hz_ / 1000000ULL + 1 - tick0;
  out_.trace.reserve(static_cast<size_t>(n_ticks / std::max<uint32_t>(1, o_.trace_every) + 1));
  uint64_t digest = 0xcbf29ce484222325ULL;
  start();
  uint64_t tick = 0;
  for (; tick < n_ticks; ++tick) {
    const uint64_t t_us = (tick0 + tick) * 1000000ULL / rate_hz_;
    apply_events(t_us);
    sync_states(t_us);
    const rvp::core::SensorFrame frame = sensors(tick0 + tick, t_us);
    const rvp::core::ActuatorCommand cmd = ap_->update(frame);
    if (variant_ != nullptr) variant_->after_tick(*ap_, dt_s_, t_us);
    ReplaySample s{t_us, vehicle_.state(), cmd, ap_->armed(), synced_now_};
    digest = fnv_words(digest, s.state);
    digest = fnv_words(digest, s.cmd);
    if (tick % std::max<uint32_t>(1, o_.trace_every) == 0) out_.trace.push_back(s);
    const double t_next_s = static_cast<double>(tick0 + tick + 1) / static_cast<double>(rate_hz_);
    // A disturbance record at t_d is the d^ of the step ending at t_d (core/logger
    // DisturbanceObserver: from s(t_d - dt), u(t_d - dt)), so the step [t, t + dt) holds the
    // latest record with t_d <= t + dt.
    const uint64_t t_next_us = (tick0 + tick + 1) * 1000000ULL / rate_hz_;
    vehicle_.step(cmd, disturbance(t_next_us), dt_s_, t_next_s);
    if (check_accident(t_next_s) && o_.stop_at_accident) {
      ++tick;
      break;
    }
  }
  out_.ticks = tick;
  out_.replayed_s = static_cast<double>(tick) / static_cast<double>(rate_hz_);
  out_.digest = digest;
  out_.accident = detector_.accident();
  out_.check_trip_s = failsafe_.first_s();
  if (in_.accident.recorded_happened.has_value()) {
    const bool rec = *in_.accident.recorded_happened;
    bool same = out_.accident.happened == rec;
    if (same && rec && !in_.accident.recorded_kind.empty()) {
      const std::string& k = in_.accident.recorded_kind;
      const bool rec_crash = k.rfind("crash", 0) == 0;
      const bool rep_crash = out_.accident.kind.rfind("crash", 0) == 0;
      same = rec_crash ? rep_crash : out_.accident.kind == k;
    }
    out_.reproduced = same;
  }
  out_.pre_accident = pre_acc_.finish();
  out_.normal_matched = out_.pre_accident.samples == 0 ||
                        (out_.pre_accident.mean_pos_m <= o_.match_pos_m &&
                         out_.pre_accident.mean_att_deg <= o_.match_att_deg);
  return std::move(out_);  // a run is used once: moving the trace out saves a copy of it
}

}  // namespace

ReplayOutcome replay(const ReplayInput& input, const ReplayPolicy& policy, const ReplayOptions& options) {
  if (input.boot.loop_rate_hz == 0) throw std::invalid_argument("replay input: loop rate 0");
  if (policy.sync_every < 1) throw std::invalid_argument("replay policy: sync_every must be >= 1");
  // The log's fault, not the caller's: runtime_error (policy mistakes are invalid_argument).
  const uint64_t extra_us = static_cast<uint64_t>(std::llround(std::max(0.0, options.extra_s) * 1e6));
  if (input.t_end_us < input.t_start_us) throw std::invalid_argument("replay input: ends before it starts");
  if (input.t_end_us - input.t_start_us + extra_us > kMaxReplaySpanUs) {
    throw std::runtime_error("the log spans " + std::to_string((input.t_end_us - input.t_start_us) / 1000000ULL) +
                                " s (t = " + std::to_string(input.t_start_us / 1000000ULL) + " to " +
                                std::to_string(input.t_end_us / 1000000ULL) +
                                " s): a replay runs at most 6 h; a longer span is a hole in the log (`rvplayer log stats`)");
  }
  if (syncs_by_correction(policy)) {
    const std::vector<SyncCorrection> c =
        whatif_corrections(input, options.corrections != nullptr ? *options.corrections
                                                                 : vanilla_corrections(input, policy.sync_every, options));
    ReplayOptions with = options;
    with.corrections = &c;
    ReplayRun run(input, policy, with);
    return run.run();
  }
  ReplayRun run(input, policy, options);
  return run.run();
}

std::vector<SyncCorrection> vanilla_corrections(const ReplayInput& input, int sync_every,
                                                const ReplayOptions& options) {
  ReplayPolicy vanilla;
  vanilla.sync_every = sync_every;
  vanilla.sync_source = SyncSource::kRecorded;
  ReplayOptions o = options;
  o.corrections = nullptr;
  o.trace_every = 1u << 30;  // only the corrections are wanted
  return replay(input, vanilla, o).corrections;
}

}  // namespace rvp::replay
