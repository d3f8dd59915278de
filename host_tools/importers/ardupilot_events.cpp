// ArduPilot discrete messages -> events (see ardupilot_events.hpp).
#include "host_tools/importers/ardupilot_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "core/control/sensor_calibration.hpp"
#include "host_tools/importers/import_text.hpp"

namespace rvp::importers {

namespace core = rvp::core;

namespace {

constexpr uint64_t kBootDumpGapUs = 5000000;

// ArduPilot writes lat = lng = 0 for "here" (e.g. LAND at the current position).
bool has_position(const ApCmd& c) { return std::fabs(c.lat_deg) > 0.0 || std::fabs(c.lng_deg) > 0.0; }

// Bitwise-equal as logged (an execution repeats the uploaded item's very floats).
bool same(float a, float b) { return !(a < b) && !(b < a); }

struct OrderedEvent {
  uint64_t offset;
  core::Event e;
};

class EventBuilder {
 public:
  EventBuilder(const ArdupilotStreams& s, core::Vehicle v, const LocalFrame& origin)
      : s_(s), vehicle_(v), table_(v), origin_(origin) {}

  ArdupilotEvents run() {
    params();
    modes();
    arming();
    mission();
    std::stable_sort(ev_.begin(), ev_.end(), [](const OrderedEvent& a, const OrderedEvent& b) {
      return a.e.t_us != b.e.t_us ? a.e.t_us < b.e.t_us : a.offset < b.offset;
    });
    for (const OrderedEvent& o : ev_) out_.events.push_back(o.e);
    return std::move(out_);
  }

 private:
  size_t boot_dump_length() const {
    std::set<std::string> seen;
    for (size_t i = 0; i < s_.parm.size(); ++i) {
      const bool repeat = !seen.insert(s_.parm[i].name).second;
      const bool gap = i > 0 && s_.parm[i].t_us > s_.parm[i - 1].t_us + kBootDumpGapUs;
      if (repeat || gap) return i;
    }
    return s_.parm.size();
  }

  void params() {
    const size_t dump = boot_dump_length();
    for (size_t i = 0; i < s_.parm.size(); ++i) {
      const ApParm& p = s_.parm[i];
      const bool boot = i < dump;
      if (boot) out_.boot_params.emplace_back(p.name, p.value);
      core::ParamId id{};
      const bool known = p.name.size() <= core::kParamNameMax && rvp::ok(table_.find(p.name.c_str(), &id));
      if (!known) {
        if (boot) {
          out_.boot_unmapped.push_back(p.name);
        } else {
          out_.unmapped_params.push_back(p.name + "=" + number_text(p.value) + " at " + seconds_text(p.t_us));
        }
        continue;
      }
      if (core::is_sensor_calibration(id)) {
        // ArduPilot logs IMU and MAG already corrected by these offsets (AccX is get_accel(), MagX
        // get_field(), the offsets go to MAG's OfsX..): replaying them would correct twice.
        out_.calibration.push_back(p.name + "=" + number_text(p.value) + " at " + seconds_text(p.t_us));
        continue;
      }
      const float old_value = table_.get(id);
      if (boot && std::memcmp(&old_value, &p.value, sizeof old_value) == 0) continue;  // already ours
      // table_ holds what the replayer will: a value it refuses leaves the old one in place.
      if (table_.set(id, p.value) != rvp::Status::kOk) {
        const core::ParamInfo& info = core::ParamTable::info(id);
        out_.warnings.push_back("PARM " + p.name + "=" + number_text(p.value) + " at " + seconds_text(p.t_us) +
                                " is outside our range [" + number_text(info.min) + ", " + number_text(info.max) +
                                "] for " + p.name + "; the replayer will refuse it");
      }
      param_event(p, old_value);
      if (boot) ++out_.boot_set;
    }
  }

  // Every set is applied no earlier than the first tick (the first IMU sample): the boot dump's
  // values there, so the replayer flies the vehicle's own tuning from the start, and a set logged
  // before the first sample right after them (equal times keep file order). Before arming, so
  // the what-if search sees them as candidates: a value tampered with days before this flight is
  // in this flight's log only in its boot dump.
  void param_event(const ApParm& p, float old_value) {
    core::Event e{};
    e.t_us = s_.imu.empty() ? p.t_us : std::max(p.t_us, s_.imu.front().t_us);
    e.kind = core::EventKind::kParamSet;
    e.param_set = core::ParamSetEvent{};
    std::strncpy(e.param_set.name, p.name.c_str(), core::kParamNameMax);
    e.param_set.old_value = old_value;
    e.param_set.new_value = p.value;
    ev_.push_back({p.offset, e});
  }

  bool mode_known(int m) const {
    static const std::set<int> kCopter = {0, 2, 3, 4, 5, 6, 9};
    static const std::set<int> kRover = {0, 4, 10, 11, 15};
    return (vehicle_ == core::Vehicle::kCopter ? kCopter : kRover).count(m) != 0;
  }

  static core::EventReason mode_reason(int rsn) {
    switch (rsn) {
      case 7: return core::EventReason::kGpsGlitch;         // ModeReason::GPS_GLITCH
      case 8: return core::EventReason::kMissionComplete;   // ModeReason::MISSION_END
      case 19: return core::EventReason::kCrashCheck;       // ModeReason::CRASH_FAILSAFE
      default: return core::EventReason::kCommand;
    }
  }

  void modes() {
    int prev = -1;
    for (const ApMode& m : s_.mode) {
      if (!mode_known(m.mode) || m.mode > 255) {
        out_.warnings.push_back("MODE " + std::to_string(m.mode) + " at " + seconds_text(m.t_us) +
                                ": a mode our autopilot does not have; not imported as an event");
      } else {
        core::Event e{};
        e.t_us = m.t_us;
        e.kind = core::EventKind::kModeChange;
        e.mode_change = core::ModeChangeEvent{static_cast<uint8_t>(prev < 0 ? m.mode : prev),
                                              static_cast<uint8_t>(m.mode), mode_reason(m.reason)};
        ev_.push_back({m.offset, e});
      }
      prev = m.mode;
    }
  }

  void arming() {
    bool armed = false;
    for (const ApArm& a : s_.arm) {
      if (a.armed == armed) continue;  // the same change said by EV and ARM
      armed = a.armed;
      core::Event e{};
      e.t_us = a.t_us;
      e.kind = core::EventKind::kArm;
      e.arm = core::ArmEvent{a.armed, core::EventReason::kCommand};
      ev_.push_back({a.offset, e});
    }
  }

  // Altitude of the item above the origin, per MAV_FRAME.
  float item_alt_m(const ApCmd& c) {
    switch (c.frame) {
      case 0: return static_cast<float>(static_cast<double>(c.alt_m) - origin_.alt0_m);  // MAV_FRAME_GLOBAL: AMSL
      case 3: return c.alt_m + home_above_origin_m_;                // GLOBAL_RELATIVE_ALT: above home
      default:
        out_.warnings.push_back("CMD " + std::to_string(c.num) + " at " + seconds_text(c.t_us) + ": MAV_FRAME " +
                                std::to_string(c.frame) + " (e.g. terrain) imported as above home");
        return c.alt_m + home_above_origin_m_;
    }
  }

  core::MissionItemEvent item_of(const ApCmd& c) {
    core::MissionItemEvent it{};
    it.seq = static_cast<uint16_t>(c.num - 1);
    it.count = static_cast<uint16_t>(c.total > 0 ? c.total - 1 : 0);
    it.cmd = static_cast<uint16_t>(c.id);
    float ned[3] = {0.0f, 0.0f, 0.0f};
    if (has_position(c)) origin_.to_ned(c.lat_deg, c.lng_deg, origin_.alt0_m, ned);
    it.x_m = ned[0];
    it.y_m = ned[1];
    it.z_m = item_alt_m(c);
    it.param = c.param1;
    return it;
  }

  static bool same_item(const core::MissionItemEvent& a, const core::MissionItemEvent& b) {
    return a.cmd == b.cmd && same(a.x_m, b.x_m) && same(a.y_m, b.y_m) && same(a.z_m, b.z_m) && same(a.param, b.param);
  }

  void mission() {
    if (s_.home.known) home_above_origin_m_ = static_cast<float>(s_.home.alt_m - origin_.alt0_m);
    std::map<uint16_t, core::MissionItemEvent> uploaded;
    size_t arm_i = 0;
    bool armed = false;
    for (const ApCmd& c : s_.cmd) {
      while (arm_i < s_.arm.size() && s_.arm[arm_i].t_us <= c.t_us) armed = s_.arm[arm_i++].armed;
      if (c.num <= 0) {  // home
        if (!s_.home.known && has_position(c)) {
          home_above_origin_m_ = static_cast<float>(static_cast<double>(c.alt_m) - origin_.alt0_m);
        }
        continue;
      }
      const core::MissionItemEvent it = item_of(c);
      const auto up = uploaded.find(it.seq);
      const bool executed = c.executed || (armed && up != uploaded.end() && same_item(up->second, it));
      core::Event e{};
      e.t_us = c.t_us;
      e.kind = executed ? core::EventKind::kMissionCurrent : core::EventKind::kMissionItem;
      e.mission = it;
      if (executed) e.mission.count = 0;
      else uploaded[it.seq] = it;
      ev_.push_back({c.offset, e});
    }
  }

  const ArdupilotStreams& s_;
  core::Vehicle vehicle_;
  core::ParamTable table_;  // our defaults, then every set the replayer accepts, in file order
  LocalFrame origin_;
  float home_above_origin_m_ = 0.0f;
  std::vector<OrderedEvent> ev_;
  ArdupilotEvents out_;
};

}  // namespace

ArdupilotEvents import_ardupilot_events(const ArdupilotStreams& s, core::Vehicle vehicle, const LocalFrame& origin) {
  return EventBuilder(s, vehicle, origin).run();
}

}  // namespace rvp::importers
