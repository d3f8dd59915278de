// The PX4 -> ArduPilot parameter table (see px4_param_map.hpp). Sources of the units: PX4's
// parameter reference (MPC_*, MC_*, NAV_*, RTL_*, GND_*) and ArduPilot's (ATC_*, PSC_*, WPNAV_*).
#include "host_tools/importers/px4_param_map.hpp"

namespace rvp::importers {

const std::vector<Px4ParamRow>& px4_param_rows() {
  static const std::vector<Px4ParamRow> rows = {
      // Rate loop (PX4 parallel form with MC_*RATE_K = 1; ArduCopter AC_AttitudeControl_Multi).
      {"MC_ROLLRATE_P", "ATC_RAT_RLL_P", 1.0, true, false, "rad/s error -> normalised torque, both"},
      {"MC_ROLLRATE_I", "ATC_RAT_RLL_I", 1.0, true, false, "same units"},
      {"MC_ROLLRATE_D", "ATC_RAT_RLL_D", 1.0, true, false, "same units"},
      {"MC_ROLLRATE_FF", "ATC_RAT_RLL_FF", 1.0, true, false, "same units"},
      {"MC_RR_INT_LIM", "ATC_RAT_RLL_IMAX", 1.0, true, false, "normalised torque, both"},
      {"MC_PITCHRATE_P", "ATC_RAT_PIT_P", 1.0, true, false, "same units"},
      {"MC_PITCHRATE_I", "ATC_RAT_PIT_I", 1.0, true, false, "same units"},
      {"MC_PITCHRATE_D", "ATC_RAT_PIT_D", 1.0, true, false, "same units"},
      {"MC_PITCHRATE_FF", "ATC_RAT_PIT_FF", 1.0, true, false, "same units"},
      {"MC_PR_INT_LIM", "ATC_RAT_PIT_IMAX", 1.0, true, false, "normalised torque, both"},
      {"MC_YAWRATE_P", "ATC_RAT_YAW_P", 1.0, true, false, "same units"},
      {"MC_YAWRATE_I", "ATC_RAT_YAW_I", 1.0, true, false, "same units"},
      {"MC_YAWRATE_D", "ATC_RAT_YAW_D", 1.0, true, false, "same units"},
      {"MC_YAWRATE_FF", "ATC_RAT_YAW_FF", 1.0, true, false, "same units"},
      {"MC_YR_INT_LIM", "ATC_RAT_YAW_IMAX", 1.0, true, false, "normalised torque, both"},
      // Angle loop: rad error -> rad/s rate target (1/s), both.
      {"MC_ROLL_P", "ATC_ANG_RLL_P", 1.0, true, false, "1/s, both"},
      {"MC_PITCH_P", "ATC_ANG_PIT_P", 1.0, true, false, "1/s, both"},
      {"MC_YAW_P", "ATC_ANG_YAW_P", 1.0, true, false, "1/s, both"},
      // Position controller: PX4 works in m, m/s, m/s/s, ArduCopter in cm, cm/s, cm/s/s; a gain
      // from velocity error to acceleration is 1/s in both, so it is unchanged.
      {"MPC_XY_P", "PSC_POSXY_P", 1.0, true, false, "1/s, both"},
      {"MPC_XY_VEL_P_ACC", "PSC_VELXY_P", 1.0, true, false, "(m/s/s)/(m/s) = (cm/s/s)/(cm/s) = 1/s"},
      {"MPC_XY_VEL_I_ACC", "PSC_VELXY_I", 1.0, true, false, "1/s/s, both"},
      {"MPC_XY_VEL_D_ACC", "PSC_VELXY_D", 1.0, true, false, "dimensionless, both"},
      {"MPC_Z_P", "PSC_POSZ_P", 1.0, true, false, "1/s, both"},
      {"MPC_Z_VEL_P_ACC", "PSC_VELZ_P", 1.0, true, false, "1/s, both"},
      // Speeds, accelerations, distances, angles: unit conversions.
      {"MPC_XY_CRUISE", "WPNAV_SPEED", 100.0, true, false, "m/s -> cm/s"},
      {"MPC_ACC_HOR", "WPNAV_ACCEL", 100.0, true, false, "m/s/s -> cm/s/s"},
      {"MPC_Z_V_AUTO_UP", "WPNAV_SPEED_UP", 100.0, true, false, "m/s -> cm/s"},
      {"MPC_Z_V_AUTO_DN", "WPNAV_SPEED_DN", 100.0, true, false, "m/s -> cm/s"},
      {"NAV_ACC_RAD", "WPNAV_RADIUS", 100.0, true, false, "m -> cm"},
      {"MPC_TILTMAX_AIR", "ANGLE_MAX", 100.0, true, false, "deg -> cdeg"},
      {"MPC_LAND_SPEED", "LAND_SPEED", 100.0, true, false, "m/s -> cm/s"},
      {"RTL_RETURN_ALT", "RTL_ALT", 100.0, true, false, "m -> cm"},
      {"MPC_THR_HOVER", "MOT_THST_HOVER", 1.0, true, false, "hover throttle 0..1, both"},
      // Rover (PX4 rover_pos_control GND_*; ArduRover AR_AttitudeControl, AR_WPNav, AP_L1).
      {"GND_SPEED_P", "ATC_SPEED_P", 1.0, false, true, "throttle 0..1 per m/s, both"},
      {"GND_SPEED_I", "ATC_SPEED_I", 1.0, false, true, "same units"},
      {"GND_SPEED_D", "ATC_SPEED_D", 1.0, false, true, "same units"},
      {"GND_SPEED_IMAX", "ATC_SPEED_IMAX", 1.0, false, true, "throttle 0..1, both"},
      {"GND_SPEED_TRIM", "WP_SPEED", 1.0, false, true, "m/s, both (the auto-mode cruise speed)"},
      {"GND_L1_PERIOD", "NAVL1_PERIOD", 1.0, false, true, "s, both"},
      {"GND_L1_DAMPING", "NAVL1_DAMPING", 1.0, false, true, "dimensionless, both"},
      {"NAV_ACC_RAD", "WP_RADIUS", 1.0, false, true, "m, both"},
  };
  return rows;
}

std::optional<MappedParam> map_px4_param(const std::string& px4_name, double px4_value, ImportedVehicle vehicle) {
  const bool quad = vehicle == ImportedVehicle::kQuad;
  for (const Px4ParamRow& r : px4_param_rows()) {
    if (px4_name != r.px4 || (quad ? !r.copter : !r.rover)) continue;
    return MappedParam{r.ardupilot, px4_value * r.scale};
  }
  return std::nullopt;
}

}  // namespace rvp::importers
