// px4_import_report (see px4_import_report.hpp).
#include "host_tools/importers/px4_import_report.hpp"

#include <cstdio>
#include <sstream>

#include "host_tools/importers/px4_import.hpp"
#include "host_tools/importers/px4_series.hpp"

namespace rvp::importers {
namespace {

using rvp::core::Event;
using rvp::core::EventKind;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string describe(const Event& e) {
  const std::string t = fmt("%12.6f s  ", static_cast<double>(e.t_us) * 1e-6);
  switch (e.kind) {
    case EventKind::kParamSet:
      return t + "param " + e.param_set.name + " " + fmt("%g", static_cast<double>(e.param_set.old_value)) + " -> " +
             fmt("%g", static_cast<double>(e.param_set.new_value));
    case EventKind::kModeChange:
      return t + "mode " + std::to_string(e.mode_change.old_mode) + " -> " + std::to_string(e.mode_change.new_mode);
    case EventKind::kArm:
      return t + (e.arm.armed ? "armed" : "disarmed");
    case EventKind::kMissionItem:
    case EventKind::kMissionCurrent:
      return t + (e.kind == EventKind::kMissionItem ? "mission item " : "mission current ") +
             std::to_string(e.mission.seq) + " cmd " + std::to_string(e.mission.cmd) + " at N " +
             fmt("%.2f", static_cast<double>(e.mission.x_m)) + " E " + fmt("%.2f", static_cast<double>(e.mission.y_m)) +
             " alt " + fmt("%.2f", static_cast<double>(e.mission.z_m)) + " m";
  }
  return t + "?";
}

void topics_section(const UlogFile& log, std::ostream& out) {
  const std::set<std::string>& used = px4_imported_topics();
  out << "topics (" << log.topics.size() << "): name, instance, messages, logged rate, imported\n";
  for (const UlogTopic& t : log.topics) {
    const TopicSeries s(&t);
    const bool imported = used.count(t.name) != 0 && t.multi_id == 0;
    out << "  " << t.name << " " << static_cast<int>(t.multi_id) << " " << t.messages << " "
        << (s.size() >= 2 ? fmt("%.1f Hz", s.median_rate_hz()) : std::string("-")) << " " << (imported ? "yes" : "no")
        << "\n";
  }
}

void params_section(const UlogFile& log, const ImportedFlight& f, std::ostream& out) {
  size_t sets = 0;
  for (const Event& e : f.events) sets += e.kind == EventKind::kParamSet ? 1u : 0u;
  out << "\nparameters: " << log.initial_params.size() << " initial, " << log.param_changes.size()
      << " changed in flight, " << log.default_params.size() << " defaults (Q)\n";
  out << "  mapped to our parameters: " << sets
      << " sets (initial values that differ from our defaults, set at the first tick; changes at their time)\n";
  out << "  unmapped (" << f.unmapped_params.size() << "):\n";
  for (const std::string& p : f.unmapped_params) out << "    " << p << "\n";
}

void reader_section(const UlogFile& log, std::ostream& out) {
  out << "\nfile: ULog version " << static_cast<int>(log.version) << ", " << log.formats.size()
      << " formats, messages:";
  for (const auto& [type, n] : log.stats.messages) out << " " << type << "=" << n;
  out << "\n";
  if (!log.stats.resync_offsets.empty()) {
    out << "  resynchronised " << log.stats.resync_offsets.size() << " times, " << log.stats.skipped_bytes
        << " bytes skipped\n";
  }
  for (const auto& [key, value] : log.info) {
    if (value.size() <= 80) out << "  info " << key << " = " << value << "\n";
  }
}

}  // namespace

std::string px4_import_report(const UlogFile& log, const ImportedFlight& f) {
  std::ostringstream out;
  const double s =
      f.ticks.empty() ? 0.0 : static_cast<double>(f.ticks.back().frame.t_us - f.ticks.front().frame.t_us) * 1e-6;
  out << "PX4 ULog import of " << log.path << "\n";
  out << "vehicle " << (f.vehicle == ImportedVehicle::kQuad ? "quad" : "rover") << ", " << f.ticks.size()
      << " ticks at " << f.loop_rate_hz << " Hz, " << fmt("%.3f", s)
      << " s from t = " << fmt("%.6f s", f.ticks.empty() ? 0.0 : static_cast<double>(f.ticks.front().frame.t_us) * 1e-6)
      << " (PX4 boot time)\n\n";
  topics_section(log, out);
  params_section(log, f, out);
  out << "\nevents (" << f.events.size() << "):\n";
  for (const Event& e : f.events) out << "  " << describe(e) << "\n";
  out << "\nwarnings (" << f.warnings.size() << "):\n";
  for (const std::string& w : f.warnings) out << "  " << w << "\n";
  reader_section(log, out);
  out << "\nlogged messages (" << log.strings.size() << "):\n";
  for (const UlogString& m : log.strings) {
    out << "  " << fmt("%12.6f s", static_cast<double>(m.t_us) * 1e-6) << " [" << static_cast<char>(m.level) << "] "
        << m.text << "\n";
  }
  return out.str();
}

}  // namespace rvp::importers
