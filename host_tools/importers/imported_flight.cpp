// write_onboard_log (see imported_flight.hpp).
#include "host_tools/importers/imported_flight.hpp"

#include <stdexcept>

#include "core/logger/adaptive_logger.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"

namespace rvp::importers {

void write_onboard_log(const ImportedFlight& f, const rvp::core::LoggerModel& model, const std::string& path) {
  if (f.ticks.empty()) throw std::runtime_error(f.source + ": nothing to log (no ticks imported)");
  rvp::core::AdaptiveLoggerConfig cfg;
  cfg.loop_rate_hz = static_cast<uint32_t>(f.loop_rate_hz + 0.5);
  const double duration_s = static_cast<double>(f.ticks.back().frame.t_us - f.ticks.front().frame.t_us) * 1e-6 + 1.0;
  rvp::logfile::OnboardLogSink sink(model, cfg,
                                    rvp::logfile::OnboardLogSink::sectors_for_flight(duration_s, f.loop_rate_hz));
  size_t next_event = 0;
  uint64_t prev_t = 0;
  for (const ImportedTick& t : f.ticks) {
    if (t.frame.t_us <= prev_t && prev_t != 0) {
      throw std::runtime_error(f.source + ": imported ticks are not strictly increasing in time");
    }
    prev_t = t.frame.t_us;
    while (next_event < f.events.size() && f.events[next_event].t_us <= t.frame.t_us) {
      sink.on_event(f.events[next_event++]);
    }
    rvp::fieldsim::TickRecord r;
    r.t_s = static_cast<double>(t.frame.t_us) * 1e-6;
    r.frame = &t.frame;
    r.estimate = &t.estimate;
    r.cmd = &t.command;
    sink.on_tick(r);
  }
  while (next_event < f.events.size()) sink.on_event(f.events[next_event++]);
  sink.finish();
  sink.write_file(path);
}

}  // namespace rvp::importers
