// libFuzzer target: the on-board log reader (the SD card image of a crashed vehicle, read by
// `rvplayer log dump|stats`, the replayer and diagnose) on arbitrary bytes: the store's crash
// recovery (storage/log_reader, log_scan, sector_format) and the libprotobuf decode of every
// recovered record (host_tools/logfile). Must never crash, hang or read out of bounds
// (ASan/UBSan); "no valid log" is the one expected error.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "host_tools/logfile/log_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  const std::vector<uint8_t> image(data, data + size);
  try {
    const rvp::logfile::LogFile log = rvp::logfile::decode_log_image(image, "<fuzz>");
    uint64_t t = 0;
    for (const rvp::logfile::LogEntry& e : log.records) t ^= rvp::logfile::record_time_us(e.record);
    (void)t;
  } catch (const rvp::logfile::LogFileError&) {
  }
  return 0;
}
