#include "host_tools/cli/command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace rvp::cli {

const Command& fly_command();
const Command& eval_command();
const Command& log_command();
const Command& sysid_command();
const Command& profile_command();
const Command& replay_command();
const Command& diagnose_command();
const Command& offload_command();
const Command& import_command();

const std::vector<const Command*>& commands() {
  static const std::vector<const Command*> all = {&fly_command(), &eval_command(), &log_command(), &sysid_command(),
                                                  &profile_command(), &replay_command(), &diagnose_command(),
                                                  &offload_command(), &import_command()};
  return all;
}

uint64_t parse_u64(const std::string& option, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  if (value.empty() || value[0] == '-') throw UsageError{option + " needs a non-negative integer, got '" + value + "'"};
  const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
  if (errno != 0 || end == value.c_str() || *end != '\0') {
    throw UsageError{option + " needs a non-negative integer, got '" + value + "'"};
  }
  return static_cast<uint64_t>(v);
}

int parse_int(const std::string& option, const std::string& value) {
  const uint64_t v = parse_u64(option, value);
  if (v > 1000000) throw UsageError{option + " is out of range: '" + value + "'"};
  return static_cast<int>(v);
}

double parse_double(const std::string& option, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (errno != 0 || end == value.c_str() || *end != '\0') {
    throw UsageError{option + " needs a number, got '" + value + "'"};
  }
  return v;
}

int parse_int_at_least(const std::string& option, const std::string& value, int min) {
  const std::string expected = option + ": expected an integer >= " + std::to_string(min) + ", got '" + value + "'";
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || errno != 0 || end == value.c_str() || *end != '\0' || v < min) throw UsageError{expected};
  if (v > 1000000) throw UsageError{option + " is out of range: '" + value + "'"};
  return static_cast<int>(v);
}

double parse_wind_mps(const std::string& option, const std::string& value) {
  const double v = parse_double(option, value);
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw UsageError{option + ": expected a wind speed >= 0 m/s, got '" + value + "'"};
  }
  return v;
}

}  // namespace rvp::cli
