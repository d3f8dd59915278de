// param_list: the X-macro list of every autopilot parameter (one row each). Included only by
// param_table.hpp / param_table.cpp.
//
// Columns: X(NAME, units, copter default, rover default, min, max, vehicles)
//   vehicles: C = copter only, R = rover only, B = both.
// Defaults are ArduCopter 4.0 / ArduRover 4.0 unless the row says DEVIATION. Names that are not
// ArduPilot parameters (the safety-check thresholds ArduPilot hard-codes, land detector, thrust
// loss) are marked "(rvp)". min/max are the range set() enforces; for controller gains it is wider
// than ArduPilot's GCS range on purpose, because ArduPilot itself accepts any value over MAVLink
// and the project studies tampered values (issue 3: PSC_VELXY_P raised ~9.5x).
// NOLINTBEGIN
#define RVP_PARAM_LIST(X)                                                      \
  /* copter rate loop (AC_AttitudeControl_Multi) */                            \
  X(ATC_RAT_RLL_P, "", 0.135f, 0.0f, 0.0f, 2.0f, C)                            \
  X(ATC_RAT_RLL_I, "", 0.135f, 0.0f, 0.0f, 4.0f, C)                            \
  X(ATC_RAT_RLL_D, "", 0.0036f, 0.0f, 0.0f, 0.2f, C)                           \
  X(ATC_RAT_RLL_FF, "", 0.0f, 0.0f, 0.0f, 1.0f, C)                             \
  X(ATC_RAT_RLL_IMAX, "", 0.5f, 0.0f, 0.0f, 1.0f, C)                           \
  X(ATC_RAT_RLL_FLTT, "Hz", 20.0f, 0.0f, 0.0f, 200.0f, C)                      \
  X(ATC_RAT_RLL_FLTD, "Hz", 20.0f, 0.0f, 0.0f, 200.0f, C)                      \
  X(ATC_RAT_PIT_P, "", 0.135f, 0.0f, 0.0f, 2.0f, C)                            \
  X(ATC_RAT_PIT_I, "", 0.135f, 0.0f, 0.0f, 4.0f, C)                            \
  X(ATC_RAT_PIT_D, "", 0.0036f, 0.0f, 0.0f, 0.2f, C)                           \
  X(ATC_RAT_PIT_FF, "", 0.0f, 0.0f, 0.0f, 1.0f, C)                             \
  X(ATC_RAT_PIT_IMAX, "", 0.5f, 0.0f, 0.0f, 1.0f, C)                           \
  X(ATC_RAT_PIT_FLTT, "Hz", 20.0f, 0.0f, 0.0f, 200.0f, C)                      \
  X(ATC_RAT_PIT_FLTD, "Hz", 20.0f, 0.0f, 0.0f, 200.0f, C)                      \
  X(ATC_RAT_YAW_P, "", 0.18f, 0.0f, 0.0f, 5.0f, C)                             \
  X(ATC_RAT_YAW_I, "", 0.018f, 0.0f, 0.0f, 2.0f, C)                            \
  X(ATC_RAT_YAW_D, "", 0.0f, 0.0f, 0.0f, 0.2f, C)                              \
  X(ATC_RAT_YAW_FF, "", 0.0f, 0.0f, 0.0f, 1.0f, C)                             \
  X(ATC_RAT_YAW_IMAX, "", 0.5f, 0.0f, 0.0f, 1.0f, C)                           \
  X(ATC_RAT_YAW_FLTE, "Hz", 2.5f, 0.0f, 0.0f, 200.0f, C)                       \
  /* copter angle loop */                                                      \
  X(ATC_ANG_RLL_P, "", 4.5f, 0.0f, 0.0f, 30.0f, C)                             \
  X(ATC_ANG_PIT_P, "", 4.5f, 0.0f, 0.0f, 30.0f, C)                             \
  X(ATC_ANG_YAW_P, "", 4.5f, 0.0f, 0.0f, 30.0f, C)                             \
  X(ATC_ACCEL_R_MAX, "cdeg/s/s", 110000.0f, 0.0f, 0.0f, 360000.0f, C)          \
  X(ATC_ACCEL_P_MAX, "cdeg/s/s", 110000.0f, 0.0f, 0.0f, 360000.0f, C)          \
  X(ATC_ACCEL_Y_MAX, "cdeg/s/s", 27000.0f, 0.0f, 0.0f, 180000.0f, C)           \
  X(ATC_RATE_FF_ENAB, "", 1.0f, 0.0f, 0.0f, 1.0f, C)                           \
  X(ATC_INPUT_TC, "s", 0.15f, 0.0f, 0.0f, 1.0f, C)                             \
  X(ATC_SLEW_YAW, "cdeg/s", 6000.0f, 0.0f, 500.0f, 18000.0f, C)                \
  X(ATC_ANG_LIM_TC, "s", 1.0f, 0.0f, 0.5f, 10.0f, C)                           \
  /* copter position controller (AC_PosControl) */                             \
  X(PSC_POSXY_P, "", 1.0f, 0.0f, 0.0f, 20.0f, C)                               \
  X(PSC_VELXY_P, "", 2.0f, 0.0f, 0.0f, 50.0f, C)                               \
  X(PSC_VELXY_I, "", 1.0f, 0.0f, 0.0f, 20.0f, C)                               \
  X(PSC_VELXY_D, "", 0.5f, 0.0f, 0.0f, 20.0f, C)                               \
  X(PSC_VELXY_IMAX, "cm/s/s", 1000.0f, 0.0f, 0.0f, 4500.0f, C)                 \
  X(PSC_VELXY_FILT, "Hz", 5.0f, 0.0f, 0.1f, 100.0f, C)                         \
  X(PSC_VELXY_D_FILT, "Hz", 5.0f, 0.0f, 0.1f, 100.0f, C)                       \
  X(PSC_POSZ_P, "", 1.0f, 0.0f, 0.0f, 20.0f, C)                                \
  X(PSC_VELZ_P, "", 5.0f, 0.0f, 0.0f, 50.0f, C)                                \
  X(PSC_ACCZ_P, "", 0.5f, 0.0f, 0.0f, 5.0f, C)                                 \
  X(PSC_ACCZ_I, "", 1.0f, 0.0f, 0.0f, 10.0f, C)                                \
  X(PSC_ACCZ_D, "", 0.0f, 0.0f, 0.0f, 1.0f, C)                                 \
  X(PSC_ACCZ_IMAX, "d%", 800.0f, 0.0f, 0.0f, 1000.0f, C)                       \
  X(PSC_ACCZ_FILT, "Hz", 20.0f, 0.0f, 1.0f, 100.0f, C)                         \
  /* copter waypoint navigation (AC_WPNav) */                                  \
  X(WPNAV_SPEED, "cm/s", 500.0f, 0.0f, 20.0f, 2000.0f, C)                      \
  X(WPNAV_ACCEL, "cm/s/s", 100.0f, 0.0f, 50.0f, 500.0f, C)                     \
  X(WPNAV_RADIUS, "cm", 200.0f, 0.0f, 5.0f, 1000.0f, C)                        \
  X(WPNAV_SPEED_UP, "cm/s", 250.0f, 0.0f, 10.0f, 1000.0f, C)                   \
  X(WPNAV_SPEED_DN, "cm/s", 150.0f, 0.0f, 10.0f, 500.0f, C)                    \
  X(WPNAV_ACCEL_Z, "cm/s/s", 100.0f, 0.0f, 50.0f, 500.0f, C)                   \
  X(WP_YAW_BEHAVIOR, "", 2.0f, 0.0f, 0.0f, 3.0f, C)                            \
  X(ANGLE_MAX, "cdeg", 3000.0f, 0.0f, 1000.0f, 8000.0f, C)                     \
  X(LAND_SPEED, "cm/s", 50.0f, 0.0f, 30.0f, 200.0f, C)                         \
  X(LAND_ALT_LOW, "cm", 1000.0f, 0.0f, 100.0f, 10000.0f, C)                    \
  X(RTL_ALT, "cm", 1500.0f, 0.0f, 200.0f, 8000.0f, C)                          \
  /* copter motors (AP_MotorsMulticopter) */                                   \
  X(MOT_THST_HOVER, "", 0.35f, 0.0f, 0.125f, 0.6875f, C)                       \
  X(MOT_HOVER_LEARN, "", 2.0f, 0.0f, 0.0f, 2.0f, C)                            \
  X(MOT_THST_EXPO, "", 0.65f, 0.0f, 0.0f, 1.0f, C)                             \
  X(MOT_SPIN_ARM, "", 0.10f, 0.0f, 0.0f, 0.3f, C)                              \
  X(MOT_SPIN_MIN, "", 0.15f, 0.0f, 0.0f, 0.3f, C)                              \
  X(MOT_SPIN_MAX, "", 0.95f, 0.0f, 0.9f, 1.0f, C)                              \
  X(MOT_YAW_HEADROOM, "d%", 200.0f, 0.0f, 0.0f, 500.0f, C)                     \
  /* failsafes and safety checks */                                            \
  /* DEVIATION(rover default): ArduRover ships FS_CRASH_CHECK 0; 2 = hold+disarm here */ \
  X(FS_CRASH_CHECK, "", 1.0f, 2.0f, 0.0f, 2.0f, B)                             \
  X(FS_THR_VALUE, "pwm", 975.0f, 0.0f, 910.0f, 1100.0f, C)                     \
  X(FS_CRASH_ANGLE, "deg", 30.0f, 0.0f, 0.0f, 180.0f, C)     /* (rvp) */       \
  X(FS_CRASH_ACCEL, "m/s/s", 3.0f, 0.0f, 0.0f, 50.0f, C)     /* (rvp) */       \
  X(FS_CRASH_TIME, "s", 2.0f, 0.0f, 0.1f, 30.0f, C)          /* (rvp) */       \
  X(LAND_DET_VZ, "m/s", 0.5f, 0.0f, 0.05f, 5.0f, C)          /* (rvp) */       \
  X(LAND_DET_THR, "", 0.6f, 0.0f, 0.05f, 1.0f, C)            /* (rvp) x hover */ \
  X(LAND_DET_ACC, "m/s/s", 1.5f, 0.0f, 0.1f, 20.0f, C)       /* (rvp) */       \
  X(LAND_DET_TIME, "s", 1.0f, 0.0f, 0.1f, 10.0f, C)          /* (rvp) */       \
  X(TLOSS_THR, "", 0.9f, 0.0f, 0.5f, 1.0f, C)                /* (rvp) */       \
  X(TLOSS_ANGLE, "deg", 15.0f, 0.0f, 1.0f, 90.0f, C)         /* (rvp) */       \
  X(TLOSS_TIME, "s", 1.0f, 0.0f, 0.1f, 10.0f, C)             /* (rvp) */       \
  /* estimator */                                                              \
  X(GPS_DELAY_MS, "ms", 150.0f, 150.0f, 0.0f, 250.0f, B)                       \
  X(EK3_POS_I_GATE, "", 500.0f, 500.0f, 100.0f, 1000.0f, B)                    \
  X(EK3_VEL_I_GATE, "", 500.0f, 500.0f, 100.0f, 1000.0f, B)                    \
  X(EK3_HGT_I_GATE, "", 500.0f, 500.0f, 100.0f, 1000.0f, B)                    \
  /* rover steering and speed (AR_AttitudeControl) */                          \
  X(ATC_STR_RAT_P, "", 0.0f, 0.2f, 0.0f, 5.0f, R)                              \
  X(ATC_STR_RAT_I, "", 0.0f, 0.2f, 0.0f, 5.0f, R)                              \
  X(ATC_STR_RAT_D, "", 0.0f, 0.0f, 0.0f, 1.0f, R)                              \
  X(ATC_STR_RAT_FF, "", 0.0f, 0.2f, 0.0f, 5.0f, R)                             \
  X(ATC_STR_RAT_IMAX, "", 0.0f, 1.0f, 0.0f, 1.0f, R)                           \
  X(ATC_STR_RAT_MAX, "deg/s", 0.0f, 360.0f, 0.0f, 1000.0f, R)                  \
  X(ATC_STR_RAT_FILT, "Hz", 0.0f, 10.0f, 0.0f, 100.0f, R)                      \
  X(ATC_SPEED_P, "", 0.0f, 0.2f, 0.0f, 5.0f, R)                                \
  X(ATC_SPEED_I, "", 0.0f, 0.2f, 0.0f, 5.0f, R)                                \
  X(ATC_SPEED_D, "", 0.0f, 0.0f, 0.0f, 1.0f, R)                                \
  X(ATC_SPEED_IMAX, "", 0.0f, 1.0f, 0.0f, 1.0f, R)                             \
  X(ATC_SPEED_FILT, "Hz", 0.0f, 10.0f, 0.0f, 100.0f, R)                        \
  X(ATC_ACCEL_MAX, "m/s/s", 0.0f, 2.0f, 0.0f, 10.0f, R)                        \
  X(CRUISE_SPEED, "m/s", 0.0f, 5.0f, 0.1f, 100.0f, R)                          \
  X(CRUISE_THROTTLE, "%", 0.0f, 50.0f, 1.0f, 100.0f, R)                        \
  X(TURN_MAX_G, "g", 0.0f, 0.6f, 0.1f, 10.0f, R)                               \
  X(WP_SPEED, "m/s", 0.0f, 2.0f, 0.0f, 100.0f, R)                              \
  X(WP_RADIUS, "m", 0.0f, 2.0f, 0.0f, 100.0f, R)                               \
  X(NAVL1_PERIOD, "s", 0.0f, 8.0f, 1.0f, 60.0f, R)                             \
  X(NAVL1_DAMPING, "", 0.0f, 0.75f, 0.6f, 1.0f, R)                             \
  X(CRASH_ANGLE, "deg", 0.0f, 0.0f, 0.0f, 180.0f, R)                           \
  X(CRASH_BLK_SPD, "m/s", 0.0f, 0.08f, 0.0f, 10.0f, R)       /* (rvp) */       \
  X(CRASH_BLK_THR, "%", 0.0f, 5.0f, 0.0f, 100.0f, R)         /* (rvp) */       \
  X(CRASH_BLK_TIME, "s", 0.0f, 2.0f, 0.1f, 60.0f, R)         /* (rvp) */       \
  /* GPS horizontal velocity noise the estimator assumes. DEVIATION(rover 0.1, not 0.3): a     \
     ground vehicle's Doppler velocity is good to a few cm/s; at 0.3 the filter trusts inertial \
     integration so much that a 0.02 m/s/s residual holds the standstill speed above           \
     CRASH_BLK_SPD. Appended last: existing parameter ids keep their values. */                \
  X(EK3_VELNE_M_NSE, "m/s", 0.3f, 0.1f, 0.05f, 5.0f, B)                       \
  /* sensor calibration (AP_Compass, AP_InertialSensor), set by the pre-flight calibration.     \
     COMPASS_OFS is ADDED to the raw field (mGauss); INS_ACCOFFS is SUBTRACTED from the raw     \
     specific force (m/s/s), as in ArduPilot. Ranges as ArduPilot's. */                         \
  X(COMPASS_OFS_X, "mGauss", 0.0f, 0.0f, -400.0f, 400.0f, B)                   \
  X(COMPASS_OFS_Y, "mGauss", 0.0f, 0.0f, -400.0f, 400.0f, B)                   \
  X(COMPASS_OFS_Z, "mGauss", 0.0f, 0.0f, -400.0f, 400.0f, B)                   \
  X(INS_ACCOFFS_X, "m/s/s", 0.0f, 0.0f, -3.5f, 3.5f, B)                        \
  X(INS_ACCOFFS_Y, "m/s/s", 0.0f, 0.0f, -3.5f, 3.5f, B)                        \
  X(INS_ACCOFFS_Z, "m/s/s", 0.0f, 0.0f, -3.5f, 3.5f, B)
// NOLINTEND
