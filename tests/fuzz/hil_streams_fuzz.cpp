// libFuzzer target: sensors.bin and hil_inputs.bin parsers (core/hil) on arbitrary bytes.
// The first input byte picks the parser; the rest is the stream. Must never crash, hang or read
// out of bounds (ASan/UBSan), whatever the bytes.
#include <cstddef>
#include <cstdint>

#include "core/hil/hil_inputs_reader.hpp"
#include "core/hil/sensor_stream_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rvp::core::hil;
  if (size < 1 || size > (1u << 20)) return 0;
  MemoryByteSource src(data + 1, static_cast<uint32_t>(size - 1));
  if ((data[0] & 1u) == 0u) {
    SensorStreamReader r(src);
    if (!rvp::ok(r.open())) return 0;
    rvp::core::SensorFrame f;
    rvp::core::ActuatorCommand u;
    while (rvp::ok(r.next(&f, &u))) {
    }
  } else {
    HilInputsReader r(src);
    if (!rvp::ok(r.open())) return 0;
    HilCommand c;
    while (rvp::ok(r.next(&c))) {
    }
  }
  return 0;
}
