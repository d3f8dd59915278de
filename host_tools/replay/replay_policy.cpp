#include "host_tools/replay/replay_policy.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/control/param_table.hpp"

namespace rvp::replay {
namespace {

bool same_event(const ReplayEvent& a, const ReplayEvent& b) {
  // Mission contents are compared through describe() plus item count: injected missions are
  // rare and describe() names the count; two different missions of equal size compare equal
  // here only if their describe() lines match too, which is acceptable for a policy key.
  return describe(a) == describe(b);
}

}  // namespace

bool SensorSources::operator==(const SensorSources& o) const {
  return imu == o.imu && gps == o.gps && baro == o.baro && mag == o.mag && rangefinder == o.rangefinder;
}

bool ReplayPolicy::operator==(const ReplayPolicy& o) const {
  if (injected_events.size() != o.injected_events.size()) return false;
  for (size_t i = 0; i < injected_events.size(); ++i) {
    if (!same_event(injected_events[i], o.injected_events[i])) return false;
  }
  return disabled_events == o.disabled_events && disturbances == o.disturbances &&
         thresholds == o.thresholds && sensors == o.sensors && state_sync == o.state_sync &&
         sync_every == o.sync_every && sync_source == o.sync_source &&
         controller_variant == o.controller_variant;
}

const char* sync_source_name(SyncSource s) {
  switch (s) {
    case SyncSource::kRecorded: return "recorded";
    case SyncSource::kCorrection: return "correction";
  }
  return "?";
}

SyncSource parse_sync_source(const std::string& s) {
  if (s == "recorded") return SyncSource::kRecorded;
  if (s == "correction") return SyncSource::kCorrection;
  throw std::invalid_argument("sync source '" + s + "' (known: recorded, correction)");
}

const char* sensor_source_name(SensorSource s) {
  switch (s) {
    case SensorSource::kSynthesised: return "synthesised";
    case SensorSource::kRecorded: return "recorded";
    case SensorSource::kOff: return "off";
  }
  return "?";
}

SensorSource parse_sensor_source(const std::string& s) {
  if (s == "synthesised" || s == "synthesized" || s == "synth") return SensorSource::kSynthesised;
  if (s == "recorded") return SensorSource::kRecorded;
  if (s == "off") return SensorSource::kOff;
  throw std::invalid_argument("sensor source '" + s + "' (known: synthesised, recorded, off)");
}

void parse_sensor_sources(const std::string& spec, SensorSources* out) {
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("sensor item '" + item + "' needs NAME=SOURCE");
    const std::string name = item.substr(0, eq);
    const SensorSource src = parse_sensor_source(item.substr(eq + 1));
    if (name == "imu") out->imu = src;
    else if (name == "gps") out->gps = src;
    else if (name == "baro") out->baro = src;
    else if (name == "mag" || name == "compass") out->mag = src;
    else if (name == "rangefinder" || name == "range") out->rangefinder = src;
    else throw std::invalid_argument("sensor '" + name + "' (known: imu, gps, baro, mag, rangefinder)");
  }
}

std::string to_string(const ReplayPolicy& p) {
  std::string out;
  auto add = [&out](const std::string& s) {
    if (!out.empty()) out += ' ';
    out += s;
  };
  if (!p.disabled_events.empty()) {
    std::string s = "disable=[";
    bool first = true;
    for (int i : p.disabled_events) {
      if (!first) s += ',';
      s += std::to_string(i);
      first = false;
    }
    add(s + "]");
  }
  for (const ReplayEvent& e : p.injected_events) add("inject{" + describe(e) + "}");
  if (!p.disturbances) add("no-disturbance");
  if (!p.thresholds.empty()) {
    std::string s = "threshold{";
    bool first = true;
    for (const auto& [name, v] : p.thresholds) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s=%.9g", first ? "" : ",", name.c_str(), static_cast<double>(v));
      s += buf;
      first = false;
    }
    add(s + "}");
  }
  const SensorSources def;
  if (!(p.sensors == def)) {
    std::string s = "sensors{";
    const std::pair<const char*, SensorSource> all[] = {{"imu", p.sensors.imu}, {"gps", p.sensors.gps},
                                                        {"baro", p.sensors.baro}, {"mag", p.sensors.mag},
                                                        {"rangefinder", p.sensors.rangefinder}};
    bool first = true;
    for (const auto& [name, src] : all) {
      if (src == SensorSource::kSynthesised) continue;
      s += std::string(first ? "" : ",") + name + "=" + sensor_source_name(src);
      first = false;
    }
    add(s + "}");
  }
  if (!p.state_sync) add("sync=off");
  else {
    if (p.sync_every != 1) add("sync-every=" + std::to_string(p.sync_every));
    if (p.sync_source != SyncSource::kRecorded) add(std::string("sync=") + sync_source_name(p.sync_source));
  }
  if (!p.controller_variant.empty()) add("variant=" + p.controller_variant);
  return out.empty() ? "vanilla" : out;
}

uint64_t hash(const ReplayPolicy& p) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : to_string(p)) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string refused_threshold(const ReplayPolicy& p, bool quad) {
  using rvp::core::ParamTable;
  const char* vehicle = quad ? "quad" : "rover";
  for (const auto& [name, value] : p.thresholds) {
    ParamTable table(quad ? rvp::core::Vehicle::kCopter : rvp::core::Vehicle::kRover);
    rvp::core::ParamId id{};
    if (table.find(name.c_str(), &id) != rvp::Status::kOk) {
      return name + ": not a parameter of the " + vehicle + " (ArduPilot names, e.g. " +
             (quad ? "FS_CRASH_ANGLE" : "CRASH_ANGLE") + ")";
    }
    if (table.set(id, value) != rvp::Status::kOk) {
      const rvp::core::ParamInfo& info = ParamTable::info(id);
      std::ostringstream os;
      os << name << "=" << value << ": outside its range [" << info.min << ", " << info.max << "]";
      if (info.units[0] != '\0') os << " " << info.units;
      return os.str();
    }
  }
  return "";
}

}  // namespace rvp::replay
