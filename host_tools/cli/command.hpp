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

}  // namespace rvp::cli
