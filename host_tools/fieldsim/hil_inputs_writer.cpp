#include "host_tools/fieldsim/hil_inputs_writer.hpp"

#include <cstring>
#include <stdexcept>

#include "core/hil/hil_inputs_format.hpp"
#include "core/hil/hil_vehicle.hpp"

namespace rvp::fieldsim {
namespace {

using rvp::core::hil::HilCommand;
using rvp::core::hil::HilCommandKind;

HilCommand named(HilCommandKind kind, const std::string& name, uint64_t tick, uint64_t t_us) {
  HilCommand c;
  c.kind = kind;
  c.tick = tick;
  c.t_us = t_us;
  std::strncpy(c.name, name.c_str(), rvp::core::hil::kHilNameChars);
  return c;
}

// Forwards every call to the real port and records the commands (the call as issued: a
// refused one is refused again identically in playback).
class RecordingPort final : public AutopilotPort {
 public:
  RecordingPort(std::unique_ptr<AutopilotPort> inner, HilInputsWriter& out) : inner_(std::move(inner)), out_(out) {}
  double rate_hz() const override { return inner_->rate_hz(); }
  void set_event_sink(rvp::core::EventSink* sink) override { inner_->set_event_sink(sink); }
  rvp::Status set_param(const std::string& name, float value, uint64_t t_us) override {
    if (name.size() <= rvp::core::hil::kHilNameChars) {  // longer names cannot exist on board
      HilCommand c = named(HilCommandKind::kParamSet, name, ticks_, t_us);
      c.value = value;
      out_.record(c);
    }
    return inner_->set_param(name, value, t_us);
  }
  rvp::Status set_mode(const std::string& mode, uint64_t t_us) override {
    const rvp::Status st = inner_->set_mode(mode, t_us);
    rvp::core::CopterMode m;
    // A name the port does not know never reached the autopilot: nothing to replay.
    if (mode.size() <= rvp::core::hil::kHilNameChars && rvp::core::hil::copter_mode_from_name(mode.c_str(), &m)) {
      out_.record(named(HilCommandKind::kSetMode, mode, ticks_, t_us));
    }
    return st;
  }
  rvp::Status arm(bool a, uint64_t t_us) override {
    HilCommand c;
    c.kind = HilCommandKind::kArm;
    c.tick = ticks_;
    c.t_us = t_us;
    c.arm = a;
    out_.record(c);
    return inner_->arm(a, t_us);
  }
  void load_mission(const rvp::core::Mission& m, uint64_t t_us) override {
    for (uint16_t i = 0; i < m.size(); ++i) {
      HilCommand c;
      c.kind = HilCommandKind::kMissionItem;
      c.tick = ticks_;
      c.t_us = t_us;
      c.index = i;
      c.item = m[i];
      out_.record(c);
    }
    HilCommand load;
    load.kind = HilCommandKind::kMissionLoad;
    load.tick = ticks_;
    load.t_us = t_us;
    load.index = m.size();
    out_.record(load);
    inner_->load_mission(m, t_us);
  }
  rvp::core::ActuatorCommand update(const rvp::core::SensorFrame& f) override {
    ++ticks_;
    return inner_->update(f);
  }
  const rvp::core::VehicleState& estimate() const override { return inner_->estimate(); }
  bool armed() const override { return inner_->armed(); }
  rvp::core::MissionProgress progress() const override { return inner_->progress(); }
  const rvp::core::SafetyStatus& safety() const override { return inner_->safety(); }
  std::string mode_name() const override { return inner_->mode_name(); }
  const rvp::core::NavTarget& nav_target() const override { return inner_->nav_target(); }
  const rvp::core::AttitudeTarget& attitude_target() const override { return inner_->attitude_target(); }

 private:
  std::unique_ptr<AutopilotPort> inner_;
  HilInputsWriter& out_;
  uint64_t ticks_ = 0;  // update() calls so far = index of the next frame
};

void write_header(std::FILE* f, uint16_t vehicle, uint16_t rate_hz, uint64_t seed, uint32_t config_bytes,
                  uint32_t count) {
  rvp::core::hil::HilInputsHeader h{};
  h.format_version = rvp::core::hil::kHilInputsVersion;
  h.command_bytes = rvp::core::hil::kHilCommandBytes;
  h.vehicle = vehicle;
  h.rate_hz = rate_hz;
  h.seed = seed;
  h.config_bytes = config_bytes;
  h.command_count = count;
  uint8_t b[rvp::core::hil::kHilInputsHeaderBytes];
  rvp::core::hil::encode_hil_inputs_header(h, b);
  std::fwrite(b, 1, sizeof b, f);
}

}  // namespace

HilInputsWriter::HilInputsWriter(const std::string& path, uint16_t vehicle, uint16_t rate_hz, uint64_t seed,
                                 const rvp::core::hil::HilConfig& config)
    : path_(path), vehicle_(vehicle), rate_hz_(rate_hz), seed_(seed) {
  uint8_t cfg[rvp::core::hil::kHilConfigMaxBytes];
  config_bytes_ = rvp::core::hil::encode_hil_config(config, cfg, sizeof cfg);
  if (config_bytes_ == 0) throw std::runtime_error(path + ": HIL config does not fit");
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot create");
  write_header(f_, vehicle_, rate_hz_, seed_, config_bytes_, 0);
  std::fwrite(cfg, 1, config_bytes_, f_);
}

HilInputsWriter::~HilInputsWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

std::function<std::unique_ptr<AutopilotPort>(std::unique_ptr<AutopilotPort>)> HilInputsWriter::wrapper() {
  return [this](std::unique_ptr<AutopilotPort> inner) -> std::unique_ptr<AutopilotPort> {
    return std::make_unique<RecordingPort>(std::move(inner), *this);
  };
}

void HilInputsWriter::record(const rvp::core::hil::HilCommand& c) {
  uint8_t b[rvp::core::hil::kHilCommandBytes];
  rvp::core::hil::encode_hil_command(c, b);
  if (f_ != nullptr) std::fwrite(b, 1, sizeof b, f_);
  ++count_;
}

void HilInputsWriter::close() {
  if (f_ == nullptr) return;
  bool bad = std::fseek(f_, 0, SEEK_SET) != 0;
  if (!bad) write_header(f_, vehicle_, rate_hz_, seed_, config_bytes_, count_);
  bad = bad || std::ferror(f_) != 0;
  bad = (std::fclose(f_) != 0) || bad;
  f_ = nullptr;
  if (bad) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace rvp::fieldsim
