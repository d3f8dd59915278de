// lagged_commands: the model input z(k) for every tick of a trace, produced exactly as the
// vehicle's logger and the replayer produce it (core/model/command_lag.hpp: z(k) from the
// commands up to k − 1). Host only. Complexity O(n) / Allocates the output / any thread.
#pragma once
#include <vector>

#include "core/model/command_lag.hpp"
#include "host_tools/sysid/profile_trace.hpp"

namespace rvp::sysid {

std::vector<rvp::core::ActuatorCommand> lagged_commands(const ProfileTrace& t,
                                                        rvp::core::model::CommandLag lag);

}  // namespace rvp::sysid
