#include "host_tools/sysid/lagged_commands.hpp"

namespace rvp::sysid {

std::vector<rvp::core::ActuatorCommand> lagged_commands(const ProfileTrace& t,
                                                        rvp::core::model::CommandLag lag) {
  std::vector<rvp::core::ActuatorCommand> z(t.samples.size());
  lag.reset();
  for (size_t k = 0; k < t.samples.size(); ++k) {
    z[k] = lag.push(t.samples[k == 0 ? 0 : k - 1].cmd);  // tick 0 primes with its own command
  }
  return z;
}

}  // namespace rvp::sysid
