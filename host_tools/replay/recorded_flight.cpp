#include "host_tools/replay/recorded_flight.hpp"

#include "host_tools/fieldsim/flight_tap.hpp"
#include "host_tools/fieldsim/truth_state.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"
#include "host_tools/replay/log_replay_input.hpp"

namespace rvp::replay {
namespace {

// The logger tap plus a ground-truth recorder and the controller-trace instrumentation (the
// runner takes one tap; the recorders only listen).
class LoggingTruthTap final : public rvp::fieldsim::FlightTap {
 public:
  LoggingTruthTap(rvp::logfile::OnboardLogSink* sink, std::vector<StateSample>* truth,
                  std::vector<StateSample>* estimate, std::vector<rvp::fieldsim::ControllerSample>* controllers,
                  bool rover)
      : sink_(sink), truth_(truth), estimate_(estimate), controllers_(controllers), rover_(rover) {}
  void on_event(const rvp::core::Event& e) noexcept override { sink_->on_event(e); }
  void on_tick(const rvp::fieldsim::TickRecord& r) override {
    sink_->on_tick(r);
    StateSample s;
    s.t_us = r.frame->t_us;
    const rvp::fieldsim::TruthState& t = *r.truth;
    const Eigen::Vector3d e = rvp::fieldsim::euler_zyx(t.att_body_to_ned);
    for (int i = 0; i < 3; ++i) {
      s.state.pos_ned_m[i] = static_cast<float>(t.pos_ned_m[i]);
      s.state.vel_ned_mps[i] = static_cast<float>(t.vel_ned_mps[i]);
      s.state.euler_rad[i] = static_cast<float>(e[i]);
      s.state.rates_body_radps[i] = static_cast<float>(t.rates_body_radps[i]);
    }
    truth_->push_back(s);
    estimate_->push_back(StateSample{s.t_us, *r.estimate});
    controllers_->push_back(rvp::fieldsim::controller_sample_of(r, rover_));
  }

 private:
  rvp::logfile::OnboardLogSink* sink_;
  std::vector<StateSample>* truth_;
  std::vector<StateSample>* estimate_;
  std::vector<rvp::fieldsim::ControllerSample>* controllers_;
  bool rover_;
};

}  // namespace

RecordedFlight record_flight(const rvp::proto::Scenario& scenario, const rvp::core::LoggerModel& model,
                             rvp::fieldsim::FlyOptions options) {
  RecordedFlight f;
  rvp::core::AdaptiveLoggerConfig cfg;
  const bool quad = scenario.vehicle() == rvp::proto::VEHICLE_QUAD;
  cfg.loop_rate_hz = quad ? 400u : 50u;
  rvp::logfile::OnboardLogSink sink(
      model, cfg, rvp::logfile::OnboardLogSink::sectors_for_flight(scenario.duration_s(), cfg.loop_rate_hz));
  LoggingTruthTap tap(&sink, &f.truth, &f.estimate, &f.controllers, !quad);
  options.tap = &tap;
  f.result = rvp::fieldsim::fly(scenario, options);
  sink.finish();
  f.log = rvp::logfile::decode_log_image(sink.image(), scenario.name() + "/onboard.rvlog");
  f.input = replay_input_from_log(f.log, model);
  f.input.accident = accident_spec_from(scenario);
  f.input.accident.recorded_happened = f.result.accident.happened;
  f.input.accident.recorded_kind = f.result.accident.kind;
  f.input.accident.recorded_t_s = f.result.accident.t_s;
  if (f.result.accident.happened) {
    const Eigen::Vector3d& p = f.result.accident.pos_ned_m;
    f.input.accident.genuine_pos_ned_m = std::array<double, 3>{p.x(), p.y(), p.z()};
  }
  return f;
}

}  // namespace rvp::replay
