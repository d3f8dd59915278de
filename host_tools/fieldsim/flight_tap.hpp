// FlightTap: what the vehicle's on-board software sees of a flight, handed to a passenger on the
// vehicle (the on-board logger, host_tools/fieldsim/onboard_log_sink.hpp). FlyOptions::tap is
// called by the flight runner:
//   - on_event() for every autopilot event, synchronously, at the moment the autopilot emits it
//     (the same stream the autopilot's EventSink gets on a real vehicle, also before the loop:
//     mission upload, initial mode);
//   - on_tick() once per control tick, after the autopilot's update(), with the sensor frame it
//     read, its state estimate and its command.
// Unlike FlightObserver (ground-truth recorders), a tap must use only what the vehicle has: the
// frame, the estimate, the command, the events — never the truth state or the wind.
// Host only. Called from the runner's thread; no concurrency.
#pragma once
#include "core/control/event.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

class FlightTap : public FlightObserver, public rvp::core::EventSink {
 public:
  ~FlightTap() override = default;
};

// Forwards every event to `first` and then to `second` (either may be null).
class EventTee final : public rvp::core::EventSink {
 public:
  EventTee(rvp::core::EventSink* first, rvp::core::EventSink* second) : first_(first), second_(second) {}
  virtual ~EventTee() = default;
  void on_event(const rvp::core::Event& e) noexcept override {
    if (first_ != nullptr) first_->on_event(e);
    if (second_ != nullptr) second_->on_event(e);
  }

 private:
  rvp::core::EventSink* first_;
  rvp::core::EventSink* second_;
};

}  // namespace rvp::fieldsim
