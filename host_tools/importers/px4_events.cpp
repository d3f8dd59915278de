// PX4 parameter, status and mission events (see px4_events.hpp).
#include "host_tools/importers/px4_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/control/param_table.hpp"
#include "host_tools/importers/px4_mode_map.hpp"
#include "host_tools/importers/px4_param_map.hpp"
#include "host_tools/importers/px4_series.hpp"

#include "host_tools/importers/import_text.hpp"

namespace rvp::importers {
namespace {

using rvp::core::Event;
using rvp::core::EventKind;

rvp::core::Vehicle table_vehicle(ImportedVehicle v) {
  return v == ImportedVehicle::kQuad ? rvp::core::Vehicle::kCopter : rvp::core::Vehicle::kRover;
}

// Tracks every mapped parameter's current value (our default until the log sets it).
class ParamImporter {
 public:
  explicit ParamImporter(ImportedFlight* f) : f_(f), table_(table_vehicle(f->vehicle)) {}

  void set(const std::string& px4, double px4_value, uint64_t t_us, bool initial) {
    const auto m = map_px4_param(px4, px4_value, f_->vehicle);
    rvp::core::ParamId id{};
    if (!m || table_.find(m->name.c_str(), &id) != rvp::Status::kOk) {
      f_->unmapped_params.push_back(px4 + "=" + number_text(px4_value) + (initial ? " initial" : " at " + seconds_text(t_us)));
      return;
    }
    const float old_value = table_.get(id);
    const float new_value = static_cast<float>(m->value);
    if (initial && std::memcmp(&new_value, &old_value, sizeof new_value) == 0) return;  // already ours
    if (table_.set(id, new_value) != rvp::Status::kOk) {
      f_->warnings.push_back(px4 + "=" + number_text(px4_value) + " -> " + m->name + "=" + number_text(m->value) +
                             " is outside our range for " + m->name + "; the replayer will refuse it");
    }
    Event e{};
    e.t_us = t_us;
    e.kind = EventKind::kParamSet;
    std::snprintf(e.param_set.name, sizeof e.param_set.name, "%s", m->name.c_str());
    e.param_set.old_value = old_value;
    e.param_set.new_value = new_value;
    f_->events.push_back(e);
  }

 private:
  ImportedFlight* f_;
  rvp::core::ParamTable table_;
};

// PX4's rate controller multiplies P, I and D by MC_*RATE_K (the "ideal" form); the map assumes
// the parallel form (K = 1).
void warn_rate_gain_k(const UlogFile& log, ImportedFlight* f) {
  for (const char* k : {"MC_ROLLRATE_K", "MC_PITCHRATE_K", "MC_YAWRATE_K"}) {
    const auto it = log.initial_params.find(k);
    if (it != log.initial_params.end() && std::fabs(it->second - 1.0) > 1e-6) {
      f->warnings.push_back(std::string(k) + " = " + number_text(it->second) +
                            ": the imported rate gains are PX4's P/I/D without this factor");
    }
  }
}

Event mode_event(uint64_t t_us, uint8_t old_mode, uint8_t new_mode) {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kModeChange;
  e.mode_change = rvp::core::ModeChangeEvent{old_mode, new_mode, rvp::core::EventReason::kCommand};
  return e;
}

Event arm_event(uint64_t t_us, bool armed) {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kArm;
  e.arm = rvp::core::ArmEvent{armed, rvp::core::EventReason::kCommand};
  return e;
}

struct PlannedItem {
  uint16_t cmd = 0;
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  bool alt_relative = true;
  double home_above_origin_m = 0.0;  // what a relative alt_m is measured from
  float param = 0.0f;
};

// home_position's valid altitudes (AMSL) in time order: PX4 moves home (at arming, by command),
// and an item's relative altitude is above the home in force when the navigator took it.
class HomeAltitudes {
 public:
  explicit HomeAltitudes(const TopicSeries& s) {
    const int alt = s.col("alt"), valid = s.col("valid_alt");
    for (size_t i = 0; i < s.size(); ++i) {
      const double a = s.at(i, alt);
      if (std::isfinite(a) && (valid < 0 || s.at(i, valid) > 0.5)) samples_.emplace_back(s.t_us(i), a);
    }
  }
  bool known() const { return !samples_.empty(); }
  // The latest at or before t; an item logged before any home was set gets the first one.
  double at(uint64_t t_us) const {
    double a = samples_.front().second;
    for (const auto& [t, alt] : samples_) {
      if (t > t_us) break;
      a = alt;
    }
    return a;
  }

 private:
  std::vector<std::pair<uint64_t, double>> samples_;
};

Event mission_event(EventKind kind, uint64_t t_us, uint16_t seq, uint16_t count, const PlannedItem* item,
                    const GeoOrigin& origin) {
  Event e{};
  e.t_us = t_us;
  e.kind = kind;
  e.mission = rvp::core::MissionItemEvent{};
  e.mission.seq = seq;
  e.mission.count = count;
  if (item != nullptr) {
    double ned[3] = {0.0, 0.0, 0.0};
    if (origin.valid) origin.ned(item->lat_deg, item->lon_deg, item->alt_relative ? origin.alt_m : item->alt_m, ned);
    e.mission.cmd = item->cmd;
    e.mission.x_m = static_cast<float>(ned[0]);
    e.mission.y_m = static_cast<float>(ned[1]);
    e.mission.z_m = static_cast<float>(item->alt_relative ? item->alt_m + item->home_above_origin_m : -ned[2]);
    e.mission.param = item->param;
  }
  return e;
}

// navigator_mission_item: the items as they became current, by sequence number.
std::map<uint16_t, PlannedItem> planned_items(const TopicSeries& s, const HomeAltitudes& home,
                                              const GeoOrigin& origin) {
  std::map<uint16_t, PlannedItem> items;
  const int seq = s.col("sequence_current"), cmd = s.col("nav_cmd"), lat = s.col("latitude"),
            lon = s.col("longitude"), alt = s.col("altitude"), rel = s.col("altitude_is_relative"),
            hold = s.col("time_inside");
  for (size_t i = 0; i < s.size(); ++i) {
    const double q = s.at(i, seq), c = s.at(i, cmd);
    // Both are uint16_t in PX4's format; NaN (a short message, no such column) or a value out of
    // range (a hostile format's float) is no item, and casting it would be undefined.
    if (!(q >= 0.0 && q < 65536.0) || !(c >= 0.0 && c < 65536.0)) continue;
    PlannedItem it;
    it.cmd = static_cast<uint16_t>(c);
    it.lat_deg = s.at(i, lat);
    it.lon_deg = s.at(i, lon);
    it.alt_m = s.at(i, alt);
    it.alt_relative = rel < 0 || s.at(i, rel) > 0.5;
    if (it.alt_relative && home.known() && origin.valid) it.home_above_origin_m = home.at(s.t_us(i)) - origin.alt_m;
    it.param = hold < 0 ? 0.0f : static_cast<float>(s.at(i, hold));
    items[static_cast<uint16_t>(q)] = it;
  }
  return items;
}

// kMissionCurrent at every change of `column` in `s`.
void current_item_events(const TopicSeries& s, const std::string& column, const std::map<uint16_t, PlannedItem>& items,
                         const GeoOrigin& origin, ImportedFlight* f) {
  const int c = s.col(column);
  long last = -1;
  for (size_t i = 0; i < s.size(); ++i) {
    const double q = s.at(i, c);
    if (!(q >= 0.0 && q < 65536.0) || static_cast<long>(q) == last) continue;
    last = static_cast<long>(q);
    const auto it = items.find(static_cast<uint16_t>(q));
    f->events.push_back(mission_event(EventKind::kMissionCurrent, s.t_us(i), static_cast<uint16_t>(q), 0,
                                      it == items.end() ? nullptr : &it->second, origin));
  }
}

uint16_t mission_total(const TopicSeries& result, size_t fallback) {
  const int c = result.col("seq_total");
  double total = 0.0;
  for (size_t i = 0; i < result.size(); ++i) {
    const double v = result.at(i, c);
    if (v > total && v < 65536.0) total = v;
  }
  // Without a total, the highest item's seq + 1: 65536 for a (corrupt) seq 65535, which no
  // uint16_t holds (the cast was undefined; ulog_fuzz, UBSan).
  return static_cast<uint16_t>(total > 0.0 ? total : static_cast<double>(std::min<size_t>(fallback, 65535)));
}

}  // namespace

void import_px4_params(const UlogFile& log, const Px4EventContext& ctx, ImportedFlight* f) {
  ParamImporter params(f);
  for (const auto& [name, value] : log.initial_params) params.set(name, value, ctx.first_tick_us, true);
  for (const UlogParamChange& c : log.param_changes) params.set(c.name, c.value, c.t_us, false);
  warn_rate_gain_k(log, f);
}

void import_px4_status(const UlogFile& log, ImportedFlight* f) {
  const TopicSeries s(log.topic("vehicle_status"));
  if (!s.present()) {
    f->warnings.push_back("no vehicle_status: no mode changes or arming imported");
    return;
  }
  const int nav = s.col("nav_state"), arming = s.col("arming_state");
  long last_nav = -1;
  bool armed = false;
  int mode = -1;  // our mode in force (-1: none yet)
  for (size_t i = 0; i < s.size(); ++i) {
    const double n = s.at(i, nav);
    if (n >= 0.0 && n < 256.0 && static_cast<long>(n) != last_nav) {
      last_nav = static_cast<long>(n);
      const auto ours = map_px4_nav_state(static_cast<int>(n), f->vehicle);
      if (!ours) {
        f->warnings.push_back("vehicle_status at " + seconds_text(s.t_us(i)) + ": PX4 mode " +
                              px4_nav_state_name(static_cast<int>(n)) + " has no mode of ours; not imported");
      } else if (static_cast<int>(*ours) != mode) {
        f->events.push_back(mode_event(s.t_us(i), static_cast<uint8_t>(mode < 0 ? *ours : mode), *ours));
        mode = *ours;
      }
    }
    const double a = s.at(i, arming);
    // arming_state is a uint8_t: NaN or a value out of its range (undefined to cast) is not armed.
    const bool now_armed = a >= 0.0 && a < 256.0 && px4_armed(static_cast<int>(a));
    if (now_armed != armed) f->events.push_back(arm_event(s.t_us(i), now_armed));
    armed = now_armed;
  }
}

void import_px4_mission(const UlogFile& log, const Px4EventContext& ctx, ImportedFlight* f) {
  const TopicSeries items_topic(log.topic("navigator_mission_item"));
  const TopicSeries result(log.topic("mission_result"));
  if (!items_topic.present() && !result.present()) {
    f->warnings.push_back("no mission_result or navigator_mission_item: no mission imported");
    return;
  }
  const TopicSeries home_topic(log.topic("home_position"));
  const HomeAltitudes home(home_topic);
  const std::map<uint16_t, PlannedItem> items = planned_items(items_topic, home, ctx.origin);
  const bool any_relative =
      std::any_of(items.begin(), items.end(), [](const auto& kv) { return kv.second.alt_relative; });
  if (any_relative && !home.known()) {
    f->warnings.push_back(std::string(home_topic.present() ? "home_position has no valid altitude"
                                                           : "no home_position") +
                          ": relative mission altitudes are taken as above the origin (home's height above it "
                          "unknown, 0 assumed)");
  }
  const uint16_t total = mission_total(result, items.empty() ? 0 : items.rbegin()->first + 1u);
  for (const auto& [seq, item] : items) {
    f->events.push_back(mission_event(EventKind::kMissionItem, ctx.first_tick_us, seq, total, &item, ctx.origin));
  }
  f->warnings.push_back("mission: " + std::to_string(items.size()) + " of " + std::to_string(total) +
                        " items known (navigator_mission_item logs an item only when it becomes current; PX4 "
                        "does not log the upload), set at the log start");
  if (!ctx.origin.valid && !items.empty()) {
    f->warnings.push_back("mission items have no local position (no origin: no GPS fix, no EKF reference)");
  }
  if (result.present()) {
    current_item_events(result, "seq_current", items, ctx.origin, f);
  } else {
    current_item_events(items_topic, "sequence_current", items, ctx.origin, f);
  }
}

}  // namespace rvp::importers
