# host_tools/cli: the rvplayer executable. Each subcommand is one <name>_command.cpp listed in
# command_registry.cpp.
add_executable(rvplayer
  main.cpp
  command_registry.cpp
  fly_command.cpp
  eval_command.cpp
  log_command.cpp
  log_size_bench.cpp
  sysid_command.cpp
  profile_command.cpp
  replay_command.cpp
  replay_bench.cpp
  diagnose_command.cpp
  offload_command.cpp
  import_command.cpp
  import_px4.cpp
  log_input_loading.cpp
  attack_eval.cpp
  bench_inputs.cpp
)
target_link_libraries(rvplayer PRIVATE rvp_importer_dataflash rvp_importer_ulog rvp_offload rvp_diagnosis_report rvp_replay_eval rvp_onboard_log rvp_sysid rvp_report rvp_fieldsim rvp_core rvp_platform_linux rvp_proto_host rvp_eigen rvp_warnings)
# The benchmarks' built-in scenarios, so they run from any working directory.
target_compile_definitions(rvplayer PRIVATE RVP_SOURCE_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
