// RecordedFlight: one field-simulator flight with the vehicle's on-board logger riding along
// (host_tools/logfile OnboardLogSink), kept in memory: the decoded on-board log, the replay input
// built from it, and the full-rate ground truth (for evaluation only - the replay never sees it).
// Used by the replay benchmarks (`rvplayer eval replay-*`) and the end-to-end replay tests.
// Host only.
#pragma once
#include <vector>

#include "core/logger/logger_model.hpp"
#include "host_tools/fieldsim/controller_trace.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/replay/replay_input.hpp"
#include "scenario.pb.h"

namespace rvp::replay {

struct RecordedFlight {
  rvp::fieldsim::FlightResult result;
  rvp::logfile::LogFile log;
  ReplayInput input;               // accident spec from the scenario + the flight's accident
  std::vector<StateSample> truth;  // every tick: truth position, velocity, attitude, rates
  // Every tick: the vehicle's own state estimate, i.e. a log of the states at the control-loop
  // rate, the paper's §V-B "ground truth" for replay accuracy (for evaluation only).
  std::vector<StateSample> estimate;
  // Every tick: the controllers' tracking errors, as a MAYDAY-style instrumentation would log
  // them on the vehicle (for the MAYDAY baseline only; RVPlayer never reads it).
  std::vector<rvp::fieldsim::ControllerSample> controllers;
};

// Flies `scenario` with `options` (options.tap is replaced by the logger). Throws on failure.
RecordedFlight record_flight(const rvp::proto::Scenario& scenario, const rvp::core::LoggerModel& model,
                             rvp::fieldsim::FlyOptions options = {});

}  // namespace rvp::replay
