// ReplayExecutor: runs many replays of one input in parallel on a std::thread pool. Each worker
// takes the next policy index from an atomic counter and writes outcome[index]; replays share
// only the read-only input (and the vanilla corrections, computed first), so the outcomes (and their digests) are the same for any thread
// count and any completion order. Host only.
#pragma once
#include <vector>

#include "host_tools/replay/replayer.hpp"

namespace rvp::replay {

// threads = 0: std::thread::hardware_concurrency(). Returns outcomes in policy order. An
// exception in any replay is rethrown (the first by policy index) after all workers stop.
std::vector<ReplayOutcome> replay_all(const ReplayInput& input, const std::vector<ReplayPolicy>& policies,
                                      const ReplayOptions& options = {}, unsigned threads = 0);

}  // namespace rvp::replay
