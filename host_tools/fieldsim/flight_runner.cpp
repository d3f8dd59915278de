#include "host_tools/fieldsim/flight_runner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "host_tools/fieldsim/autopilot_port.hpp"
#include "host_tools/fieldsim/flight_tap.hpp"
#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/fieldsim/planned_path.hpp"
#include "host_tools/fieldsim/preflight_calibration.hpp"
#include "host_tools/fieldsim/quad_plant.hpp"
#include "host_tools/fieldsim/rover_plant.hpp"
#include "host_tools/fieldsim/sensor_spoofer.hpp"
#include "host_tools/fieldsim/sensor_suite.hpp"
#include "host_tools/fieldsim/wind_field.hpp"

namespace rvp::fieldsim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<ObstacleShape> obstacles_from(const rvp::proto::Environment& env) {
  std::vector<ObstacleShape> out;
  for (const auto& o : env.obstacle()) {
    ObstacleShape s;
    s.north_m = o.north_m();
    s.east_m = o.east_m();
    s.yaw_rad = o.yaw_deg() * kDegToRad;
    double dx = 0.0, dy = 0.0, dh = 0.0;
    if (o.kind() == rvp::proto::Obstacle::OBSTACLE_WALL) {
      s.kind = ObstacleKind::kWall; dx = 0.3; dy = 10.0; dh = 3.0;
    } else if (o.kind() == rvp::proto::Obstacle::OBSTACLE_CONE) {
      s.kind = ObstacleKind::kCone; dx = 0.35; dy = 0.35; dh = 0.7;
    } else {
      s.kind = ObstacleKind::kPerson; dx = 0.5; dy = 0.5; dh = 1.8;
    }
    s.size_x_m = o.size_x_m() > 0.0 ? o.size_x_m() : dx;
    s.size_y_m = o.size_y_m() > 0.0 ? o.size_y_m() : dy;
    s.height_m = o.height_m() > 0.0 ? o.height_m() : dh;
    out.push_back(s);
  }
  return out;
}

GustProfile gust_from(const rvp::proto::Gust& g, double t_start) {
  GustProfile p;
  p.t_start_s = t_start;
  p.rise_s = g.rise_s() > 0.0 ? g.rise_s() : 1.0;
  p.hold_s = g.hold_s();
  p.fall_s = g.fall_s() > 0.0 ? g.fall_s() : 1.0;
  p.speed_mps = g.speed_mps();
  p.from_dir_deg = g.dir_deg();
  return p;
}

Eigen::Vector3d vec_from(const google::protobuf::RepeatedField<double>& v) {
  if (v.size() == 3) return Eigen::Vector3d(v.Get(0), v.Get(1), v.Get(2));
  if (v.size() == 1) return Eigen::Vector3d(v.Get(0), 0.0, 0.0);
  return Eigen::Vector3d::Zero();
}

struct TimedForce {
  double t0, t1;
  Eigen::Vector3d f;
};

}  // namespace

std::string attack_name(rvp::proto::AttackKind k) {
  if (k == rvp::proto::ATTACK_NONE) return "";
  if (k == rvp::proto::ATTACK_PARAM_TAMPERING) return "param_tampering";
  if (k == rvp::proto::ATTACK_GRADUAL_SPOOFING) return "gradual_spoofing";
  if (k == rvp::proto::ATTACK_SHORT_SPOOFING) return "short_spoofing";
  if (k == rvp::proto::ATTACK_DEFECTIVE_SAFETY_CHECK) return "defective_safety_check";
  if (k == rvp::proto::ATTACK_STRONG_DISTURBANCE) return "strong_disturbance";
  return "unknown";
}

std::string sensor_name(rvp::proto::Sensor s) {
  if (s == rvp::proto::SENSOR_GPS) return "gps";
  if (s == rvp::proto::SENSOR_BARO) return "baro";
  if (s == rvp::proto::SENSOR_RANGEFINDER) return "rangefinder";
  if (s == rvp::proto::SENSOR_GYRO) return "gyro";
  if (s == rvp::proto::SENSOR_ACCEL) return "accel";
  if (s == rvp::proto::SENSOR_COMPASS) return "compass";
  return "unknown";
}

FlightResult fly(const rvp::proto::Scenario& sc, const FlyOptions& opt, FlightObserver* observer) {
  FlightResult res;
  res.scenario_name = sc.name();
  res.vehicle = sc.vehicle();
  res.seed = opt.seed.has_value() ? *opt.seed : sc.seed();
  const bool quad = sc.vehicle() == rvp::proto::VEHICLE_QUAD;
  const uint64_t seed = res.seed;

  std::unique_ptr<AutopilotPort> ap = make_autopilot_port(sc.vehicle());
  if (opt.wrap_autopilot) ap = opt.wrap_autopilot(std::move(ap));
  AutopilotEventLog ap_log;
  EventTee event_tee(&ap_log, opt.tap);
  ap->set_event_sink(&event_tee);
  const double rate = ap->rate_hz();
  const double dt = 1.0 / rate;
  res.rate_hz = rate;

  // World.
  const auto& env = sc.environment();
  WindConfig wc;
  wc.speed_mps = env.wind_speed_mps();
  wc.from_dir_deg = env.wind_dir_deg();
  wc.turbulence_mps = env.turbulence().intensity_mps();
  wc.turbulence_length_m = env.turbulence().length_scale_m() > 0.0 ? env.turbulence().length_scale_m() : 50.0;
  for (int i = 0; i < env.gust_size(); ++i) {
    if (opt.disabled_gusts.count(i) == 0) wc.gusts.push_back(gust_from(env.gust(i), env.gust(i).t_start_s()));
  }
  WindField wind(wc, seed);
  const ObstacleMap obstacles(obstacles_from(env));
  SensorConfig scfg;
  scfg.control_rate_hz = static_cast<uint32_t>(std::lround(rate));
  scfg.has_rangefinder = quad;
  if (!quad) {
    scfg.gyro_noise_radps = 0.002;  // 50 Hz samples are averaged over more raw IMU readings
    scfg.accel_noise_mps2 = 0.03;
    scfg.gps_vel_noise_mps = 0.03;  // ground vehicle: low dynamics, Doppler speed is cleaner
  }
  for (const auto& c : env.canyon()) {
    scfg.canyons.push_back(CanyonRegion{c.north_min_m(), c.north_max_m(), c.east_min_m(), c.east_max_m(),
                                        c.extra_noise_m(), c.num_sats(), c.no_fix()});
  }
  SensorSuite sensors(scfg, seed);
  SensorSpoofer spoofer;
  std::vector<TimedForce> forces;

  const double yaw0 = sc.initial_yaw_deg() * kDegToRad;
  QuadPlantParams qp;
  if (sc.payload_kg() > 0.0) {
    // A package slung close below the centre of mass: mass adds fully, inertia a little.
    const double m0 = qp.mass_kg;
    qp.mass_kg += sc.payload_kg();
    qp.ixx_kgm2 += 0.02 * sc.payload_kg() * 0.5;
    qp.iyy_kgm2 += 0.02 * sc.payload_kg() * 0.5;
    qp.izz_kgm2 += 0.01 * sc.payload_kg() * 0.5;
    // Same motors and propellers: full thrust stays, so the hover throttle rises.
    const double f_hover0 = (1.0 - qp.thrust_expo) * qp.hover_throttle + qp.thrust_expo * qp.hover_throttle * qp.hover_throttle;
    const double f_hover = f_hover0 * qp.mass_kg / m0;
    const double e = qp.thrust_expo;
    qp.hover_throttle = (-(1.0 - e) + std::sqrt((1.0 - e) * (1.0 - e) + 4.0 * e * f_hover)) / (2.0 * e);
  }
  qp.cda_xy_m2 += sc.payload_cda_m2();
  qp.cda_z_m2 += 0.8 * sc.payload_cda_m2();
  QuadPlant quad_plant(qp);
  RoverPlant rover_plant;
  quad_plant.reset_on_ground(yaw0);
  rover_plant.reset(yaw0);
  auto truth = [&]() -> const TruthState& { return quad ? quad_plant.state() : rover_plant.state(); };

  const PlannedPath path(sc.mission());
  AccidentDetector detector(sc.accident(), path, rate);

  // Schedule: scenario events by time, then file order.
  std::vector<int> order(static_cast<size_t>(sc.event_size()));
  for (int i = 0; i < sc.event_size(); ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return sc.event(a).t_s() < sc.event(b).t_s(); });
  size_t next_event = 0;
  std::vector<FlightEvent> scenario_events;

  const double arm_t = sc.mission().start_s() > 0.0 ? sc.mission().start_s() : 1.0;
  bool armed_once = false;
  const auto n_ticks = static_cast<uint64_t>(std::ceil(sc.duration_s() * rate - 1e-9));
  const uint64_t progress_every = std::max<uint64_t>(1, n_ticks / 100);

  if (opt.preflight_calibration) {
    for (const CalibrationParam& p : calibrate_sensors(scfg, seed).params) (void)ap->set_param(p.name, p.value, 0);
  }
  ap->load_mission(build_mission(sc), 0);
  (void)ap->set_mode("AUTO", 0);

  double xt_sum2 = 0.0;
  uint64_t tick = 0;
  for (; tick < n_ticks; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    const uint64_t t_us = tick * 1000000ULL / static_cast<uint64_t>(std::lround(rate));

    if (!armed_once && t + 1e-9 >= arm_t) {
      armed_once = true;
      (void)ap->arm(true, t_us);
    }
    while (next_event < order.size() && sc.event(order[next_event]).t_s() <= t + 1e-9) {
      const int id = order[next_event++];
      const rvp::proto::Event& e = sc.event(id);
      FlightEvent fe;
      fe.t_us = t_us;
      fe.source = "scenario";
      fe.scenario_id = id;
      fe.malicious = e.malicious();
      fe.attack = attack_name(e.attack());
      fe.note = e.note();
      fe.applied = opt.disabled_events.count(id) == 0;
      ap_log.set_cause(id, e.malicious(), fe.attack);
      switch (e.action_case()) {
        case rvp::proto::Event::kParamSet:
          fe.kind = "param_set";
          fe.name = e.param_set().name();
          fe.value = e.param_set().value();
          if (fe.applied) {
            const rvp::Status st = ap->set_param(fe.name, static_cast<float>(fe.value), t_us);
            if (st != rvp::Status::kOk) {
              fe.applied = false;
              fe.detail = std::string("rejected: ") + rvp::to_string(st);
            }
          } else {
            fe.detail = "disabled";
          }
          break;
        case rvp::proto::Event::kMode:
          fe.kind = "mode";
          fe.name = e.mode().mode();
          if (fe.applied) {
            const rvp::Status st = ap->set_mode(fe.name, t_us);
            if (st != rvp::Status::kOk) {
              fe.applied = false;
              fe.detail = std::string("rejected: ") + rvp::to_string(st);
            }
          } else {
            fe.detail = "disabled";
          }
          break;
        case rvp::proto::Event::kArm:
          fe.kind = "arm";
          fe.value = e.arm().arm() ? 1.0 : 0.0;
          if (fe.applied) (void)ap->arm(e.arm().arm(), t_us);
          else fe.detail = "disabled";
          break;
        case rvp::proto::Event::kGradualSpoof: {
          const auto& g = e.gradual_spoof();
          fe.kind = "gradual_spoof";
          fe.name = sensor_name(g.sensor());
          fe.value = g.rate_per_s();
          SpoofAttack a;
          a.sensor = g.sensor();
          a.gradual = true;
          a.vec = vec_from(g.direction()).normalized();
          a.rate_per_s = g.rate_per_s();
          a.max_offset = g.max_offset();
          a.t0_s = t;
          a.duration_s = g.duration_s();
          if (fe.applied) spoofer.add(a);
          else fe.detail = "disabled";
          break;
        }
        case rvp::proto::Event::kShortSpoof: {
          const auto& s = e.short_spoof();
          fe.kind = "short_spoof";
          fe.name = sensor_name(s.sensor());
          SpoofAttack a;
          a.sensor = s.sensor();
          a.vec = vec_from(s.offset());
          a.t0_s = t;
          a.duration_s = s.duration_s();
          fe.value = a.vec.norm();
          if (fe.applied) spoofer.add(a);
          else fe.detail = "disabled";
          break;
        }
        case rvp::proto::Event::kExternalForce:
          fe.kind = "external_force";
          fe.value = vec_from(e.external_force().force_ned_n()).norm();
          if (fe.applied) {
            forces.push_back(TimedForce{t, t + e.external_force().duration_s(),
                                        vec_from(e.external_force().force_ned_n())});
          } else {
            fe.detail = "disabled";
          }
          break;
        case rvp::proto::Event::kGust:
          fe.kind = "gust";
          fe.value = e.gust().speed_mps();
          if (fe.applied) wind.add_gust(gust_from(e.gust(), t));
          else fe.detail = "disabled";
          break;
        case rvp::proto::Event::ACTION_NOT_SET:
          break;
      }
      ap_log.set_cause(-1, false, "");
      scenario_events.push_back(std::move(fe));
    }

    const rvp::core::SensorFrame clean = sensors.sample(tick, truth());
    const rvp::core::SensorFrame frame = spoofer.empty() ? clean : spoofer.apply(clean, t);
    const rvp::core::ActuatorCommand cmd = ap->update(frame);
    const Eigen::Vector3d w = wind.sample(t);
    const rvp::core::MissionProgress prog = ap->progress();
    const bool on_mission = ap->armed() && !prog.complete;
    const double dev = path.distance_m(truth().pos_ned_m.x(), truth().pos_ned_m.y());
    if (on_mission) {
      xt_sum2 += dev * dev;
      res.crosstrack_max_m = std::max(res.crosstrack_max_m, dev);
      ++res.crosstrack_samples;
    }
    if (prog.complete) res.mission_complete = true;

    if (observer != nullptr || opt.tap != nullptr) {
      TickRecord r;
      r.tick = tick;
      r.t_s = t;
      r.truth = &truth();
      r.frame = &frame;
      r.cmd = &cmd;
      r.estimate = &ap->estimate();
      r.nav_target = &ap->nav_target();
      r.attitude_target = &ap->attitude_target();
      r.wind_ned_mps = w;
      r.battery_v = quad ? quad_plant.battery_v() : 0.0;
      r.armed = ap->armed();
      r.on_mission = on_mission;
      r.path_deviation_m = dev;
      if (observer != nullptr) observer->on_tick(r);
      if (opt.tap != nullptr) opt.tap->on_tick(r);
    }

    Eigen::Vector3d f_ext = Eigen::Vector3d::Zero();
    for (const TimedForce& f : forces) {
      if (t >= f.t0 && t < f.t1) f_ext += f.f;
    }
    if (quad) {
      const std::array<double, 4> m = {static_cast<double>(cmd.motor[0]), static_cast<double>(cmd.motor[1]),
                                       static_cast<double>(cmd.motor[2]), static_cast<double>(cmd.motor[3])};
      quad_plant.step(dt, m, w, f_ext, obstacles);
    } else {
      rover_plant.step(dt, static_cast<double>(cmd.motor[0]), static_cast<double>(cmd.motor[1]), w,
                       f_ext, obstacles);
    }

    AccidentInputs in;
    in.t_s = t + dt;
    in.truth = &truth();
    in.crash = quad ? &quad_plant.crash() : &rover_plant.crash();
    in.on_mission = on_mission;
    if (!quad) {
      in.contact_obstacle = rover_plant.contact_obstacle();
      in.contact_s = rover_plant.contact_duration_s();
    }
    if (detector.update(in)) {
      ++tick;
      break;
    }
    if (opt.progress && tick % progress_every == 0) {
      opt.progress(static_cast<double>(tick) / static_cast<double>(n_ticks), t);
    }
  }
  res.ticks = tick;
  res.flown_s = static_cast<double>(tick) * dt;
  res.accident = detector.accident();
  if (res.crosstrack_samples > 0) {
    res.crosstrack_rms_m = std::sqrt(xt_sum2 / static_cast<double>(res.crosstrack_samples));
  }
  res.final_pos_ned_m = truth().pos_ned_m;
  res.final_mode = ap->mode_name();
  res.final_armed = ap->armed();

  // Merge scenario and autopilot events by time (stable: scenario event first at equal times,
  // as it caused what the autopilot emitted).
  std::vector<FlightEvent>& ap_events = ap_log.events();
  res.events.reserve(scenario_events.size() + ap_events.size());
  std::merge(scenario_events.begin(), scenario_events.end(), ap_events.begin(), ap_events.end(),
             std::back_inserter(res.events),
             [](const FlightEvent& a, const FlightEvent& b) { return a.t_us < b.t_us; });
  return res;
}

}  // namespace rvp::fieldsim
