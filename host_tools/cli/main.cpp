// rvplayer: the host tool. `rvplayer <command> [options]`; `rvplayer --help` lists the commands.
// The composition root of the host side: commands build what they need and pass it by reference.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "rvplayer - robotic-vehicle forensics by replay with what-if reasoning\n\n"
         "usage: rvplayer <command> [options]\n"
         "       rvplayer <command> --help     details and examples for one command\n\n"
         "commands:\n";
  for (const rvp::cli::Command* c : rvp::cli::commands()) {
    std::string name = c->name;
    name.resize(12, ' ');
    out << "  " << name << c->summary << "\n";
  }
  out << "\nexample: rvplayer fly scenarios/motivating_example.txtpb --out out/motivating\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(std::cerr);
    return rvp::cli::kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    if (args.size() >= 2) {
      for (const rvp::cli::Command* c : rvp::cli::commands()) {
        if (args[1] == c->name) {
          c->help(std::cout);
          return rvp::cli::kExitOk;
        }
      }
    }
    print_usage(std::cout);
    return rvp::cli::kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "rvplayer 0.1.0\n";
    return rvp::cli::kExitOk;
  }
  for (const rvp::cli::Command* c : rvp::cli::commands()) {
    if (args[0] != c->name) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const std::string& a : rest) {
      if (a == "--help" || a == "-h") {
        c->help(std::cout);
        return rvp::cli::kExitOk;
      }
    }
    try {
      return c->run(rest);
    } catch (const rvp::cli::UsageError& e) {
      std::cerr << "rvplayer " << c->name << ": " << e.message << "\n"
                << "try 'rvplayer " << c->name << " --help'\n";
      return rvp::cli::kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "rvplayer " << c->name << ": error: " << e.what() << "\n";
      return rvp::cli::kExitFailure;
    }
  }
  std::cerr << "rvplayer: unknown command '" << args[0] << "'\n";
  print_usage(std::cerr);
  return rvp::cli::kExitUsage;
}
