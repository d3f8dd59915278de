// rvplayer log size-bench: bytes per flight-hour of the adaptive on-board logger and its reduction
// vs. naive full-rate logging of the same fields, per scenario and wind speed; logger tick cost.
// Host only. Throws UsageError on bad arguments.
#pragma once
#include <string>
#include <vector>

namespace rvp::cli {

int run_log_size_bench(const std::vector<std::string>& args);

}  // namespace rvp::cli
