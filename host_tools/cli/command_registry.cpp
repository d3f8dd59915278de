#include "host_tools/cli/command.hpp"

#include <cerrno>
#include <cstdlib>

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

}  // namespace rvp::cli
