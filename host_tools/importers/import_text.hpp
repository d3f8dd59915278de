// Number formatting shared by the importers' warnings and reports (host only).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace rvp::importers {

// "12.345 s" from microseconds.
inline std::string seconds_text(uint64_t t_us) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f s", static_cast<double>(t_us) * 1e-6);
  return b;
}

// A parameter value as a log analyst reads it: up to 7 significant digits, no trailing zeros.
inline std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", v);
  return b;
}

}  // namespace rvp::importers
