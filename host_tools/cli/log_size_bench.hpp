// rvplayer eval log-size (alias: rvplayer log size-bench): bytes per flight-hour of the adaptive
// on-board logger and its reduction vs. naive full-rate logging of the same fields, per scenario,
// wind speed and raw-sensor placement; encoded bytes per record kind; alpha statistics; logger
// tick cost. Sizes: median over --runs flights with seeds seed, seed+1, ... Host only.
//
// Naive baseline ("the same fields at full rate"): every control tick one State record, one
// Disturbance record (alpha 1) and one RawSensors record with the IMU and every slow sensor that
// has a new reading on that tick — what the logger itself writes at alpha = 1 with a State
// record every tick — plus the same Boot / event / gap records as the adaptive log. Framed bytes
// (varint length + LogRecord), like the adaptive log's records; sector headers excluded on both
// sides (card_MB/h reports the medium usage including them).
// Throws UsageError on bad arguments.
#pragma once
#include <string>
#include <vector>

namespace rvp::cli {

int run_log_size_bench(const std::vector<std::string>& args);

}  // namespace rvp::cli
