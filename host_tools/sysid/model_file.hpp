// Model file: proto/model.proto VehicleModel in binary form (FILE) and protobuf text form
// (FILE.txt next to it, for people and diffs). Written by `rvplayer sysid`, read by
// `rvplayer profile`, the replayer and whoever builds the firmware's model. Host only.
//
// to_identified_model() checks what a loader must: format_version 1, a known vehicle, every
// coefficient the vehicle's core/model needs present by name (extra names rejected too), 12
// E_max values, and coeff_digest equal to the digest of the coefficients as loaded; it throws
// ModelFileError naming the file and the problem.
// Binary serialisation is deterministic (fixed field order, no maps, deterministic flag).
#pragma once
#include <stdexcept>
#include <string>

#include "core/model/identified_model.hpp"
#include "model.pb.h"

namespace rvp::sysid {

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr uint32_t kModelFormatVersion = 1;
inline constexpr const char* kCreatedBy = "rvplayer sysid 0.1.0";

// Coefficients, digest, E_max, dt of `m` into a VehicleModel (fit metrics and traces: caller).
rvp::proto::VehicleModel to_proto(const rvp::core::model::IdentifiedModel& m);

rvp::core::model::IdentifiedModel to_identified_model(const rvp::proto::VehicleModel& p,
                                                      const std::string& source_name);

std::string serialize_deterministic(const rvp::proto::VehicleModel& p);

// Writes `path` (binary) and `path + ".txt"` (text). Throws std::runtime_error on I/O errors.
void write_model_file(const rvp::proto::VehicleModel& p, const std::string& path);

// Reads a binary model file (or, if the name ends in ".txt", the text form).
rvp::proto::VehicleModel read_model_file(const std::string& path);

}  // namespace rvp::sysid
