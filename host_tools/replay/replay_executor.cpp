#include "host_tools/replay/replay_executor.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <thread>

namespace rvp::replay {

std::vector<ReplayOutcome> replay_all(const ReplayInput& input, const std::vector<ReplayPolicy>& policies,
                                      const ReplayOptions& options, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<size_t>(1, policies.size())));
  // What-if replays synchronise by the vanilla replay's corrections: compute them once per sync
  // interval here instead of once per replay.
  std::map<int, std::vector<SyncCorrection>> corrections;
  if (options.corrections == nullptr) {
    for (const ReplayPolicy& p : policies) {
      if (syncs_by_correction(p) && p.sync_every >= 1 && corrections.count(p.sync_every) == 0) {
        corrections[p.sync_every] = vanilla_corrections(input, p.sync_every, options);
      }
    }
  }
  std::vector<ReplayOutcome> out(policies.size());
  std::vector<std::exception_ptr> errors(policies.size());
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (;;) {
      const size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= policies.size()) return;
      try {
        const auto c = corrections.find(policies[i].sync_every);
        if (!syncs_by_correction(policies[i]) || c == corrections.end()) {
          out[i] = replay(input, policies[i], options);
        } else {
          ReplayOptions with = options;
          with.corrections = &c->second;
          out[i] = replay(input, policies[i], with);
        }
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

}  // namespace rvp::replay
