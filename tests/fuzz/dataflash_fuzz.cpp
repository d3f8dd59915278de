// libFuzzer target: hostile bytes as an ArduPilot DataFlash log (host_tools/importers). Every
// field of every decoded message is read through each accessor; then the whole import runs as a
// quad and as a rover (streams, events, ticks) and its report renders. Any input must decode or
// throw DataflashError; an import must give strictly increasing ticks on its loop grid and
// time-ordered events, or throw std::runtime_error. Crashes, sanitizer reports, hangs, other
// exceptions and broken invariants are bugs. Seed corpus: the importer test's fixtures, e.g.
// `RVP_DATAFLASH_FIXTURE_DIR=corpus host_tools_importers_dataflash_import_test` then cut them
// (`head -c 16384 corpus/quad_square.bin > corpus/q16k`).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "host_tools/importers/ardupilot_import.hpp"
#include "host_tools/importers/dataflash_reader.hpp"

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

void check_invariants(const imp::ImportedFlight& f) {
  const uint64_t period_us = f.vehicle == imp::ImportedVehicle::kRover ? 20000 : 2500;
  for (size_t k = 1; k < f.ticks.size(); ++k) {
    if (f.ticks[k].frame.t_us != f.ticks[k - 1].frame.t_us + period_us) std::abort();
  }
  for (size_t i = 1; i < f.events.size(); ++i) {
    if (f.events[i].t_us < f.events[i - 1].t_us) std::abort();
  }
}

void import_as(const std::vector<uint8_t>& bytes, bool rover) {
  imp::ArdupilotImportOptions opt;
  opt.rover = rover;
  opt.max_duration_s = 5.0;  // keeps a damaged TimeUS from asking for gigabytes of ticks (and runs fast)
  try {
    const imp::ArdupilotImport r = imp::import_ardupilot(bytes, "fuzz.bin", opt);
    check_invariants(r.flight);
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
