// `rvplayer import px4`: a PX4 ULog (.ulg) -> DIR/onboard.rvlog + DIR/import_report.txt
// (host_tools/importers/px4_import.hpp). Dispatched by import_command.cpp. Host only.
#pragma once
#include <ostream>
#include <string>

namespace rvp::cli {

void import_px4_help(std::ostream& out);
// Exit status: kExitOk, or kExitFailure with the file, offset and expectation on stderr.
// ignore_log_vehicle: import even where the log says it is another vehicle (--ignore-log-vehicle).
int import_px4_run(const std::string& file, const std::string& model_path, const std::string& out_dir, bool rover,
                   bool ignore_log_vehicle);

}  // namespace rvp::cli
