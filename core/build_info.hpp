// Identity of the firmware build, written into every log's boot record.
#pragma once

namespace rvp::core {

// e.g. "rvplayer 0.1.0 cortex-m4". Static storage; never null.
const char* firmware_build() noexcept;

}  // namespace rvp::core
