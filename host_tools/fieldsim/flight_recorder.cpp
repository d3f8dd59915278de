#include "host_tools/fieldsim/flight_recorder.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "host_tools/fieldsim/flight_report.hpp"
#include "host_tools/fieldsim/hil_inputs_writer.hpp"
#include "host_tools/fieldsim/profile_trace_writer.hpp"
#include "host_tools/fieldsim/sensor_stream_writer.hpp"
#include "host_tools/fieldsim/truth_trace_writer.hpp"

namespace rvp::fieldsim {
namespace {

class FanOut final : public FlightObserver {
 public:
  FanOut(FlightObserver* a, FlightObserver* b, FlightObserver* c = nullptr) : a_(a), b_(b), c_(c) {}
  void on_tick(const TickRecord& r) override {
    a_->on_tick(r);
    b_->on_tick(r);
    if (c_ != nullptr) c_->on_tick(r);
  }

 private:
  FlightObserver* a_;
  FlightObserver* b_;
  FlightObserver* c_;
};

}  // namespace

FlightResult fly_to_directory(const rvp::proto::Scenario& sc, const FlyOptions& opt,
                              const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create directory: " + ec.message());
  const fs::path dir(out_dir);
  const std::string truth_tmp = (dir / "truth.csv.partial").string();
  const std::string sensors_tmp = (dir / "sensors.bin.partial").string();
  const uint64_t seed = opt.seed.has_value() ? *opt.seed : sc.seed();
  const uint16_t rate = sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400 : 50;

  TruthTraceWriter truth(truth_tmp);
  SensorStreamWriter sensors(sensors_tmp, static_cast<uint16_t>(sc.vehicle()), rate, seed);
  const std::string profile_tmp = (dir / "profile.csv.partial").string();
  std::optional<ProfileTraceWriter> profile;
  if (opt.profile_trace) profile.emplace(profile_tmp, sc.vehicle(), rate, seed, sc.name());
  FanOut both(&truth, &sensors, profile ? &*profile : nullptr);
  const std::string hil_tmp = (dir / "hil_inputs.bin.partial").string();
  std::optional<HilInputsWriter> hil;
  FlyOptions fly_opt = opt;
  if (opt.hil_config != nullptr) {
    hil.emplace(hil_tmp, static_cast<uint16_t>(sc.vehicle()), rate, seed, *opt.hil_config);
    fly_opt.wrap_autopilot = hil->wrapper();
  }
  const FlightResult r = fly(sc, fly_opt, &both);
  if (hil) hil->close();
  truth.close();
  sensors.close();
  if (profile) profile->close();
  const std::string events_tmp = (dir / "events.csv.partial").string();
  const std::string accident_tmp = (dir / "accident.json.partial").string();
  write_events_csv(r, events_tmp);
  write_accident_json(r, accident_tmp);
  fs::rename(truth_tmp, dir / "truth.csv");
  fs::rename(sensors_tmp, dir / "sensors.bin");
  fs::rename(events_tmp, dir / "events.csv");
  fs::rename(accident_tmp, dir / "accident.json");
  if (hil) fs::rename(hil_tmp, dir / "hil_inputs.bin");
  if (profile) fs::rename(profile_tmp, dir / "profile.csv");
  return r;
}

}  // namespace rvp::fieldsim
