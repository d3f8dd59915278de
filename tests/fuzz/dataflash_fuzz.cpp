// libFuzzer target: hostile bytes as an ArduPilot DataFlash log (host_tools/importers). Every
// field of every decoded message is read through each accessor; then the whole import runs as a
// quad and as a rover (streams, events, ticks) and its report renders. Any input must decode or
// throw DataflashError; an import must give ticks on its loop grid (restarting only after an
// IMU gap) and time-ordered events (imported_flight_invariants.hpp), or throw
// std::runtime_error. Crashes, sanitizer reports, hangs, other exceptions and broken invariants
// are bugs. Seed corpus: the importer test's fixtures, e.g.
// `RVP_DATAFLASH_FIXTURE_DIR=corpus host_tools_importers_dataflash_import_test` then cut them
// (`head -c 16384 corpus/quad_square.bin > corpus/q16k`).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "host_tools/importers/ardupilot_import.hpp"
#include "host_tools/importers/dataflash_reader.hpp"
#include "tests/fuzz/imported_flight_invariants.hpp"

namespace {

namespace imp = rvp::importers;
namespace df = rvp::importers::dataflash;

void decode_every_field(const std::vector<uint8_t>& bytes) {
  try {
    double sink = 0.0;
    df::read_dataflash(bytes, "fuzz.bin", [&](const df::MessageView& m) {
      for (size_t f = 0; f < m.field_count(); ++f) {
        sink += m.number(f);
        sink += static_cast<double>(m.text(f).size() + m.array(f).size());
      }
    });
    (void)sink;
  } catch (const df::DataflashError&) {
  }
}

void import_as(const std::vector<uint8_t>& bytes, bool rover) {
  imp::ArdupilotImportOptions opt;
  opt.rover = rover;
  opt.max_duration_s = 5.0;  // keeps a damaged TimeUS from asking for gigabytes of ticks (and runs fast)
  try {
    const imp::ArdupilotImport r = imp::import_ardupilot(bytes, "fuzz.bin", opt);
    if (!rvp::fuzz::imported_flight_is_well_formed(r.flight)) std::abort();
    (void)imp::ardupilot_import_report(r);
  } catch (const std::runtime_error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  decode_every_field(bytes);
  import_as(bytes, false);
  import_as(bytes, true);
  return 0;
}
