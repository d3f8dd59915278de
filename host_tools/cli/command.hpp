// Command: one `rvplayer <command>` subcommand. To add one, write `<name>_command.cpp` defining a
// `const Command& <name>_command()` and list it in command_registry.cpp. Host only.
//
// Conventions for every command: `--help` prints usage + what it does + an example and exits 0;
// a usage error prints one line naming the problem plus "try 'rvplayer <cmd> --help'" on stderr
// and exits 2; a runtime failure (I/O, bad input file) prints the error and exits 1.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace rvp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct Command {
  const char* name;
  const char* summary;  // one line for `rvplayer --help`
  void (*help)(std::ostream& out);
  int (*run)(const std::vector<std::string>& args);  // args after the command name
};

const std::vector<const Command*>& commands();

// Shared argument helpers. Throw UsageError with a message naming the option.
struct UsageError {
  std::string message;
};
uint64_t parse_u64(const std::string& option, const std::string& value);
int parse_int(const std::string& option, const std::string& value);
double parse_double(const std::string& option, const std::string& value);
// For counts where 0 has no meaning (--runs, --threads): rejected rather than quietly read as 1 or
// as "every core", so the user learns the run was not what they typed.
int parse_int_at_least(const std::string& option, const std::string& value, int min);
// For wind speeds: a negative one is no wind a simulator can fly (log-size used -1 internally as
// "the scenario's own wind" and showed 0.0; replay-accuracy printed a row for it).
double parse_wind_mps(const std::string& option, const std::string& value);

}  // namespace rvp::cli
