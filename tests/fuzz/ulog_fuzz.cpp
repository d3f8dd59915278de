// libFuzzer target: PX4 ULog files (host_tools/importers: ulog_reader + the px4_* import) on
// arbitrary bytes. Any input must either parse, or throw UlogError; a parsed log must either
// import (as a quad and as a rover) into ticks on the loop grid and time-ordered events
// (imported_flight_invariants.hpp) and the report must render, or import_px4 must throw UlogError
// (no sensor_combined). Crashes, sanitizer reports, hangs, other exceptions and broken
// invariants are bugs. Seed corpus: ULogs written by
// tests/host_tools/importers/ulog_writer.hpp, e.g. the fixtures of ulog_import_test (a short
// flight is enough: `head -c 8192`).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "host_tools/importers/px4_import.hpp"
#include "host_tools/importers/px4_import_report.hpp"
#include "host_tools/importers/ulog_reader.hpp"
#include "tests/fuzz/imported_flight_invariants.hpp"

namespace {

namespace imp = rvp::importers;

void import_as(const imp::UlogFile& log, imp::ImportedVehicle v) {
  imp::ImportedFlight f;
  try {
    // 5 s keeps damaged timestamps from asking for gigabytes of ticks (and runs fast), as dataflash_fuzz.
    f = imp::import_px4(log, imp::Px4ImportOptions{v, 5.0});
  } catch (const imp::UlogError&) {
    return;
  }
  if (!rvp::fuzz::imported_flight_is_well_formed(f)) std::abort();
  (void)imp::px4_import_report(log, f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  imp::UlogFile log;
  try {
    log = imp::parse_ulog(bytes, "fuzz.ulg");
  } catch (const imp::UlogError&) {
    return 0;
  }
  import_as(log, imp::ImportedVehicle::kQuad);
  import_as(log, imp::ImportedVehicle::kRover);
  return 0;
}
