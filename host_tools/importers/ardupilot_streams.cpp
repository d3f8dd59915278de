// Collecting the mapped ArduPilot DataFlash streams (see ardupilot_streams.hpp).
#include "host_tools/importers/ardupilot_streams.hpp"

#include <cmath>
#include <functional>

namespace rvp::importers {

namespace df = rvp::importers::dataflash;

namespace {

constexpr uint8_t kEvArmed = 10;     // ArduPilot LogEvent::ARMED
constexpr uint8_t kEvDisarmed = 11;  // ArduPilot LogEvent::DISARMED

// Degrees of a Lat/Lng field: 'L' is scaled by the reader, old logs wrote plain int32 x1e7.
double degrees(const df::MessageView& m, const char* label) {
  const int i = m.format().index_of(label);
  if (i < 0) return 0.0;
  const double v = m.number(static_cast<size_t>(i));
  const char c = m.type_char(static_cast<size_t>(i));
  return (c == 'i' || c == 'I') ? v * 1e-7 : v;
}

// Integer fields (instances, ids, counts) of any numeric type; a value an int cannot hold (a
// damaged or misdeclared field) is the fallback, never an out-of-range conversion.
int as_int(const df::MessageView& m, const char* label, int fallback = 0) {
  const double v = m.get(label, fallback);
  return std::isfinite(v) && std::fabs(v) < 2.0e9 ? static_cast<int>(v) : fallback;
}

// TimeUS as an unsigned count, or -1 (absent, negative, non-finite, beyond 2^63).
double time_field_us(const df::MessageView& m, const char* label) {
  const double v = m.get(label, -1.0);
  return std::isfinite(v) && v >= 0.0 && v < 9.2e18 ? v : -1.0;
}

float as_float(const df::MessageView& m, const char* label, float fallback = 0.0f) {
  return static_cast<float>(m.get(label, fallback));
}

class Collector {
 public:
  explicit Collector(ArdupilotStreams& s) : s_(s) {}

  void visit(const df::MessageView& m) {
    t_us_ = time_of(m);
    if (!dispatch(m)) ++s_.unmapped[m.name()];
  }

 private:
  uint64_t time_of(const df::MessageView& m) {
    const double us = time_field_us(m, "TimeUS");
    if (us >= 0.0) return static_cast<uint64_t>(us);
    // Before TimeUS, a GPS message's TimeMS was the GPS time of week (up to 7 days) and its
    // boot time was T: taken as boot time, the fix and the untimed messages after it land hours off.
    const bool gps_time_of_week = (m.name() == "GPS" || m.name() == "GPS2") && m.has("TimeMS") && m.has("T");
    const double ms = time_field_us(m, gps_time_of_week ? "T" : "TimeMS");
    if (ms >= 0.0 && ms < 9.2e15) return static_cast<uint64_t>(ms * 1000.0);
    if (m.name() != "FMT") ++s_.messages_without_time;
    return t_us_;
  }

  // Each handler returns false when the message is not used (another instance, another event id).
  bool dispatch(const df::MessageView& m) {
    const std::string& n = m.name();
    bool used = false;
    if (n == "FMT") used = true;
    else if (n == "IMU") used = imu(m);
    else if (n == "GPS") used = gps(m);
    else if (n == "GPA") used = gpa(m);
    else if (n == "BARO") used = baro(m);
    else if (n == "MAG") used = mag(m);
    else if (n == "RFND") used = rfnd(m);
    else if (n == "XKF1" || n == "NKF1") used = kf(m);
    else if (n == "ATT") used = att(m);
    else if (n == "POS") used = pos(m);
    else if (n == "RCOU") used = rcou(m);
    else if (n == "PARM") used = parm(m);
    else if (n == "MODE") used = mode(m);
    else if (n == "EV") used = ev(m);
    else if (n == "ARM") used = arm(m);
    else if (n == "CMD" || n == "MISE") used = cmd(m, n == "MISE");
    else if (n == "ORGN") used = orgn(m);
    else if (n == "MSG" || n == "VER") used = firmware(m);
    if (used) ++s_.mapped[n];
    return used;
  }

  static bool instance0(const df::MessageView& m, const char* label = "I") { return std::fabs(m.get(label, 0.0)) < 0.5; }

  bool imu(const df::MessageView& m) {
    if (!instance0(m)) return false;
    s_.imu.push_back({t_us_,
                      {as_float(m, "GyrX"), as_float(m, "GyrY"), as_float(m, "GyrZ")},
                      {as_float(m, "AccX"), as_float(m, "AccY"), as_float(m, "AccZ")}});
    return true;
  }

  bool gps(const df::MessageView& m) {
    if (!instance0(m)) return false;
    s_.gps.push_back({t_us_, as_int(m, "Status"), as_int(m, "NSats"), degrees(m, "Lat"), degrees(m, "Lng"),
                      m.get("Alt"), as_float(m, "Spd"), as_float(m, "GCrs"), as_float(m, "VZ"),
                      as_float(m, "HDop", -1.0f)});
    return true;
  }

  bool gpa(const df::MessageView& m) {
    if (!instance0(m) || !m.has("HAcc")) return false;
    s_.gpa_hacc.push_back({t_us_, {as_float(m, "HAcc"), 0.0f, 0.0f}});
    return true;
  }

  bool baro(const df::MessageView& m) {
    if (!instance0(m)) return false;
    s_.baro_alt_m.push_back({t_us_, as_float(m, "Alt"), true});
    return true;
  }

  bool mag(const df::MessageView& m) {
    if (!instance0(m)) return false;
    constexpr float kGaussPerMilligauss = 0.001f;
    s_.mag_ga.push_back({t_us_,
                         {as_float(m, "MagX") * kGaussPerMilligauss, as_float(m, "MagY") * kGaussPerMilligauss,
                          as_float(m, "MagZ") * kGaussPerMilligauss}});
    return true;
  }

  bool rfnd(const df::MessageView& m) {
    if (!instance0(m, "Instance") || !instance0(m)) return false;
    constexpr int kRangeFinderGood = 4;  // RangeFinder::Status::Good
    // Older layouts log every sensor in one message (Dist1, Dist2, ...) and no status; there a
    // distance of 0 is how ArduPilot says the sensor has no reading.
    const float dist = m.has("Dist") ? as_float(m, "Dist") : as_float(m, "Dist1");
    const bool healthy = m.has("Stat") ? as_int(m, "Stat") == kRangeFinderGood : dist > 0.0f;
    s_.range_m.push_back({t_us_, dist, healthy});
    return true;
  }

  bool kf(const df::MessageView& m) {
    if (!instance0(m, "C")) return false;
    // A log with both (EKF2 and EKF3 running) is imported from EKF3, the newer one.
    if (s_.kf_source == "XKF1" && m.name() == "NKF1") return false;
    if (s_.kf_source == "NKF1" && m.name() == "XKF1") s_.kf.clear();
    s_.kf_source = m.name();
    s_.kf.push_back({t_us_,
                     {as_float(m, "PN"), as_float(m, "PE"), as_float(m, "PD")},
                     {as_float(m, "VN"), as_float(m, "VE"), as_float(m, "VD")}});
    return true;
  }

  bool att(const df::MessageView& m) {
    s_.att_deg.push_back({t_us_, {as_float(m, "Roll"), as_float(m, "Pitch"), as_float(m, "Yaw")}});
    return true;
  }

  bool pos(const df::MessageView& m) {
    s_.pos.push_back({t_us_, degrees(m, "Lat"), degrees(m, "Lng"), m.get("Alt")});
    return true;
  }

  bool rcou(const df::MessageView& m) {
    s_.rcou.push_back({t_us_, {as_float(m, "C1"), as_float(m, "C2"), as_float(m, "C3"), as_float(m, "C4")}});
    return true;
  }

  bool parm(const df::MessageView& m) {
    const int i = m.format().index_of("Name");
    if (i < 0) return false;
    s_.parm.push_back({t_us_, m.offset(), m.text(static_cast<size_t>(i)), as_float(m, "Value")});
    return true;
  }

  bool mode(const df::MessageView& m) {
    const int num = m.has("ModeNum") ? as_int(m, "ModeNum") : as_int(m, "Mode");
    s_.mode.push_back({t_us_, m.offset(), num, as_int(m, "Rsn")});
    return true;
  }

  bool ev(const df::MessageView& m) {
    const int id = as_int(m, "Id", -1);
    if (id != kEvArmed && id != kEvDisarmed) {
      ++s_.unmapped["EV Id " + std::to_string(id)];
      return false;
    }
    s_.arm.push_back({t_us_, m.offset(), id == kEvArmed});
    return true;
  }

  bool arm(const df::MessageView& m) {
    s_.arm.push_back({t_us_, m.offset(), as_int(m, "ArmState") != 0});
    return true;
  }

  bool cmd(const df::MessageView& m, bool executed) {
    s_.cmd.push_back({t_us_, m.offset(), executed, as_int(m, "CTot"), as_int(m, "CNum"), as_int(m, "CId"), as_float(m, "Prm1"),
                      degrees(m, "Lat"), degrees(m, "Lng"), as_float(m, "Alt"), as_int(m, "Frame", 3)});
    return true;
  }

  bool orgn(const df::MessageView& m) {
    const int type = as_int(m, "Type", -1);
    ApOrigin* o = type == 0 ? &s_.ekf_origin : type == 1 ? &s_.home : nullptr;
    if (o == nullptr) return false;
    *o = ApOrigin{true, degrees(m, "Lat"), degrees(m, "Lng"), m.get("Alt")};
    return true;
  }

  bool firmware(const df::MessageView& m) {
    static const char* const kNames[] = {"ArduCopter", "ArduRover", "APMrover2", "ArduPlane", "ArduSub", "Blimp",
                                         "AntennaTracker"};
    for (size_t f = 0; f < m.field_count(); ++f) {
      const std::string t = m.text(f);
      for (const char* name : kNames) {
        if (t.find(name) != std::string::npos) {
          if (s_.firmware.empty()) s_.firmware = t;
          return true;
        }
      }
    }
    return false;
  }

  ArdupilotStreams& s_;
  uint64_t t_us_ = 0;
};

}  // namespace

ArdupilotStreams collect_ardupilot_streams(const std::vector<uint8_t>& bytes, const std::string& name,
                                           df::ReadStats* stats) {
  ArdupilotStreams s;
  Collector c(s);
  const df::ReadStats r = df::read_dataflash(bytes, name, [&](const df::MessageView& m) { c.visit(m); });
  if (stats != nullptr) *stats = r;
  return s;
}

}  // namespace rvp::importers
