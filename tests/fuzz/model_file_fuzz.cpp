// libFuzzer target: model files (host_tools/logfile/model_file) on arbitrary bytes, read as binary
// protobuf (first byte even) or protobuf text (odd), as read_model_file does by file name. Any
// input must either load into a LoggerModel whose every coefficient and E_max is finite, or throw
// ModelFileError; crashes, sanitizer reports, other exceptions and non-finite values loaded are
// bugs. Seed corpus: the quad.model / rover.model (and .txt) files of scripts/make_models.sh, each
// prefixed with one byte selecting the reading.
#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "host_tools/logfile/model_file.hpp"

namespace {

template <class Coeffs>
bool all_finite(const Coeffs& c) {
  for (float v : c.to_array()) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  rvp::proto::VehicleModel m;
  const bool ok = (data[0] & 1) ? google::protobuf::TextFormat::ParseFromString(bytes, &m) : m.ParseFromString(bytes);
  if (!ok) return 0;  // read_model_file refuses it before logger_model_from sees it
  try {
    const rvp::core::LoggerModel lm = rvp::logfile::logger_model_from(m);
    const bool quad = lm.vehicle == rvp::core::pb::VehicleType::kQuad;
    if (!(quad ? all_finite(lm.quad) : all_finite(lm.rover))) std::abort();
    for (float e : lm.e_max) {
      if (!std::isfinite(e)) std::abort();
    }
  } catch (const rvp::logfile::ModelFileError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
