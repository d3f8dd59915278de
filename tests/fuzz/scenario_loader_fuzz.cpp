// libFuzzer target: the scenario loader (host_tools/fieldsim/scenario_loader) on arbitrary text.
// Any input must either load or throw ScenarioError with a message; crashes, ASan/UBSan reports,
// other exceptions and empty messages are bugs. Seed corpus: scenarios/*.txtpb.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "host_tools/fieldsim/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)rvp::fieldsim::parse_scenario_text(text, "fuzz.txtpb");
  } catch (const rvp::fieldsim::ScenarioError& e) {
    // The error must name the file (the "file, line and field" contract starts here).
    if (std::string(e.what()).rfind("fuzz.txtpb", 0) != 0) std::abort();
  }
  return 0;
}
