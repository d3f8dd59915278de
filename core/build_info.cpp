#include "core/build_info.hpp"

#ifndef RVP_VERSION
#error "RVP_VERSION must be defined by the build"
#endif
#ifndef RVP_TARGET_NAME
#error "RVP_TARGET_NAME must be defined by the build"
#endif

namespace rvp::core {

const char* firmware_build() noexcept { return "rvplayer " RVP_VERSION " " RVP_TARGET_NAME; }

}  // namespace rvp::core
