# Firmware images for the Cortex-M4F. hil_firmware_m4: HIL playback of a `rvplayer fly` run
# (sensors.bin + hil_inputs.bin in the working directory -> onboard.rvlog).
rvp_add_m4_program(hil_firmware_m4 SOURCES hil_firmware_m4.cpp LIBS rvp_storage)
target_link_libraries(hil_firmware_m4 PRIVATE rvp_warnings)
