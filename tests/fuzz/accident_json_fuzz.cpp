// libFuzzer target: accident.json (host_tools/replay/log_replay_input parse_accident_json) on
// arbitrary text. Any input must either fill the AccidentSpec (a present t_s and position finite)
// or throw std::runtime_error naming the origin; crashes, sanitizer reports, other exceptions are
// bugs. Seed corpus: accident.json files written by `rvplayer fly`.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "host_tools/replay/log_replay_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Far beyond a real file (~600 bytes); the parser itself has no limit (it scans, and once used
  // std::regex, which overflowed the stack on a 50 KB token: the old 4 KiB bound here hid that).
  if (size > 65536) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  rvp::replay::AccidentSpec spec;
  try {
    rvp::replay::parse_accident_json(text, "fuzz.json", &spec);
    if (!std::isfinite(spec.recorded_t_s)) std::abort();
    if (spec.genuine_pos_ned_m) {
      for (double v : *spec.genuine_pos_ned_m) {
        if (!std::isfinite(v)) std::abort();
      }
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz.json:", 0) != 0) std::abort();
  }
  return 0;
}
