// Model files (proto/model.proto VehicleModel, written by `rvplayer sysid`) -> core::LoggerModel,
// the input of the on-board AdaptiveLogger. Host only.
//
// load_model_file(path): binary VehicleModel, or protobuf text format if the file name ends in
// .txt (the copy `rvplayer sysid` writes next to the model) / .txtpb / .pbtxt. Coefficients are matched by name against core/model's kNames for the vehicle
// (a missing one is an error; extra ones are ignored; every value must be finite); E_max needs 12
// finite entries; coeff_digest must equal the FNV-1a 64 of the file's coefficient list
// (model.proto) when it is non-zero.
// Throws ModelFileError naming the problem.
#pragma once
#include <stdexcept>
#include <string>

#include "core/logger/logger_model.hpp"
#include "model.pb.h"

namespace rvp::logfile {

struct ModelFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

rvp::proto::VehicleModel read_model_file(const std::string& path);
core::LoggerModel logger_model_from(const rvp::proto::VehicleModel& m);
core::LoggerModel load_model_file(const std::string& path);

// model.proto coeff_digest of a coefficient list.
uint64_t coeff_digest(const rvp::proto::VehicleModel& m);

}  // namespace rvp::logfile
