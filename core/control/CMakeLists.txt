# core/control: sources are added to rvp_core with target_sources(rvp_core PRIVATE ...).
target_sources(rvp_core PRIVATE
  attitude_control.cpp
  copter_autopilot.cpp
  crash_check.cpp
  estimator.cpp
  l1_nav.cpp
  land_detector.cpp
  param_table.cpp
  pid.cpp
  position_control.cpp
  quad_mixer.cpp
  rover_autopilot.cpp
  rover_crash_check.cpp
  sensor_calibration.cpp
  thrust_loss_check.cpp
  wp_nav.cpp
)
