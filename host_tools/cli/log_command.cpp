// rvplayer log: read on-board logs (dump, stats) and measure the adaptive logger (size-bench).
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/log_input_loading.hpp"
#include "host_tools/cli/log_size_bench.hpp"
#include "host_tools/logfile/log_file.hpp"

namespace rvp::cli {
namespace {

void log_help(std::ostream& out) {
  out << "usage: rvplayer log dump LOG [--json] [--boot ID]\n"
         "       rvplayer log stats LOG [--boot ID]\n"
         "       rvplayer log size-bench --model FILE [--runs N] [--wind MPS]... SCENARIO...\n"
         "                               (all options: rvplayer eval --help, log-size)\n\n"
         "Reads an on-board log (onboard.rvlog, written by `rvplayer fly --model` or a firmware\n"
         "image) through the store's crash recovery (storage/SPEC.md) and libprotobuf (proto/log.proto).\n"
         "  dump        every recovered record in log order, one per line: text, or JSON lines\n"
         "              (--json: {\"t_us\":..,\"kind\":..,\"record\":{..}})\n"
         "  stats       records and bytes per kind, rate over time, gaps, the longest time without a\n"
         "              record (a hole a replay would tick through), alpha histogram, sectors\n"
         "              rejected by recovery, and the card's power-ups if it holds several\n"
         "  --boot ID   the power-up to read: a card keeps appending across power cycles, each with\n"
         "              its own boot id and a clock from 0 (default: the last that armed)\n"
         "  size-bench  flies each SCENARIO with the on-board logger and the --model of its vehicle (in\n"
         "              the scenario's own wind unless --wind, which overrides the steady wind speed,\n"
         "              m/s >= 0, ArduPilot SIM_WIND_SPD; repeatable) and prints bytes per flight-hour\n"
         "              and the reduction vs. naive full-rate logging of the same fields (every tick a\n"
         "              State + Disturbance + RawSensors record); tick-cost figures are medians of\n"
         "              --runs N >= 1 runs (default 3)\n\n"
         "exit status: 0 ok, 1 unreadable or corrupt log / I/O error, 2 usage error\n\n"
         "examples:\n"
         "  rvplayer log dump out/mot/onboard.rvlog --json | head\n"
         "  rvplayer log stats out/mot/onboard.rvlog\n"
         "  rvplayer log size-bench --model quad.model --wind 4 --wind 9 scenarios/quad_square.txtpb\n";
}

std::string json_of(const google::protobuf::Message& m) {
  std::string s;
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(m, &s, o);
  return s;
}

void print_recovery(const rvp::logfile::LogFile& log, std::ostream& out) {
  print_power_ups(log, out);
  const auto& s = log.stats;
  out << "# " << log.path << ": " << s.records << " records in " << s.sectors_read << " sectors";
  if (s.sectors_skipped != 0) out << ", " << s.sectors_skipped << " corrupt or stale sectors rejected";
  if (s.undecodable != 0) out << ", " << s.undecodable << " undecodable records skipped";
  if (s.cut_damaged != 0) out << ", " << s.cut_damaged << " sectors damaged after a commit (their later records lost)";
  const uint32_t power_cuts = s.sectors_cut - s.cut_damaged;
  if (power_cuts != 0) out << ", " << power_cuts << " write(s) cut by power loss (uncommitted records lost, as expected)";
  out << "\n";
}

// Damage exits 1; the line says why on stderr, whatever went to stdout.
int recovery_status(const rvp::logfile::LogFile& log) {
  const auto& s = log.stats;
  if (s.sectors_skipped == 0 && s.undecodable == 0 && s.cut_damaged == 0) return kExitOk;
  std::cerr << "rvplayer log: " << log.path << " is damaged: " << s.sectors_skipped << " sectors rejected, "
            << s.cut_damaged << " cut short inside a power-up, " << s.undecodable
            << " undecodable records (exit status 1; every record shown was recovered intact)\n";
  return kExitFailure;
}

int dump(const std::string& path, bool json, const rvp::logfile::LoadOptions& load) {
  const rvp::logfile::LogFile log = rvp::logfile::load_log(path, load);
  std::vector<const rvp::logfile::LogEntry*> in_order;
  for (const auto& e : log.records) in_order.push_back(&e);
  std::sort(in_order.begin(), in_order.end(), [](auto* a, auto* b) { return a->index < b->index; });
  if (!json) print_recovery(log, std::cout);
  for (const auto* e : in_order) {
    const char* kind = rvp::logfile::record_kind_name(e->record);
    if (json) {
      std::cout << "{\"t_us\":" << e->t_us << ",\"kind\":\"" << kind << "\",\"record\":" << json_of(e->record)
                << "}\n";
    } else {
      std::cout << e->t_us << " " << kind << " " << e->record.ShortDebugString() << "\n";
    }
  }
  if (json) print_recovery(log, std::cerr);
  return recovery_status(log);
}

int stats(const std::string& path, const rvp::logfile::LoadOptions& load) {
  const rvp::logfile::LogFile log = rvp::logfile::load_log(path, load);
  print_recovery(log, std::cout);
  std::map<std::string, std::pair<uint64_t, uint64_t>> per_kind;  // count, bytes (with length prefix)
  uint64_t total_bytes = 0;
  uint64_t t0 = UINT64_MAX, t1 = 0;
  constexpr uint64_t kBinUs = 10000000;  // rate over time in 10 s bins
  std::map<uint64_t, uint64_t> bytes_per_bin;
  uint32_t alpha_hist[10] = {};
  uint64_t gaps = 0, gap_records_lost = 0;
  for (const auto& e : log.records) {
    const uint64_t bytes = e.encoded_bytes + (e.encoded_bytes < 128 ? 1u : 2u);
    auto& k = per_kind[rvp::logfile::record_kind_name(e.record)];
    ++k.first;
    k.second += bytes;
    total_bytes += bytes;
    t0 = std::min(t0, e.t_us);
    t1 = std::max(t1, e.t_us);
    bytes_per_bin[e.t_us / kBinUs] += bytes;
    if (e.record.has_disturbance()) {
      const float a = e.record.disturbance().alpha();
      alpha_hist[std::min(9, std::max(0, static_cast<int>(a * 10.0f)))]++;
    }
    if (e.record.has_gap()) {
      const auto& g = e.record.gap();
      ++gaps;
      gap_records_lost += g.states() + g.disturbances() + g.raw_sensors() + g.events() + g.other();
      std::cout << "gap: t " << g.t_first_us() << " .. " << g.t_last_us() << " us, reason " << g.reason()
                << ", lost " << g.states() << " state " << g.disturbances() << " disturbance " << g.raw_sensors()
                << " raw " << g.events() << " event " << g.other() << " other, " << g.bytes() << " B\n";
    }
  }
  const double span_s = log.records.empty() ? 0.0 : static_cast<double>(t1 - t0) * 1e-6;
  const auto d = [](uint64_t v) { return static_cast<double>(v); };
  std::printf("span %.1f s, %llu record bytes, %.1f B/s, %.2f MB per flight-hour\n", span_s,
              static_cast<unsigned long long>(total_bytes), span_s > 0 ? d(total_bytes) / span_s : 0.0,
              span_s > 0 ? d(total_bytes) / span_s * 3600.0 / 1e6 : 0.0);
  std::printf("%-12s %10s %12s %8s\n", "kind", "records", "bytes", "share");
  for (const auto& [name, cb] : per_kind) {
    std::printf("%-12s %10llu %12llu %7.1f%%\n", name.c_str(), static_cast<unsigned long long>(cb.first),
                static_cast<unsigned long long>(cb.second), total_bytes ? 100.0 * d(cb.second) / d(total_bytes) : 0.0);
  }
  std::printf("gaps: %llu records, %llu records lost\n", static_cast<unsigned long long>(gaps),
              static_cast<unsigned long long>(gap_records_lost));
  const rvp::logfile::LogSilence quiet = rvp::logfile::longest_silence(log);
  std::printf("longest time without a record: %.3f s (from t = %.3f s)\n", static_cast<double>(quiet.length_us) * 1e-6,
              static_cast<double>(quiet.after_us) * 1e-6);
  std::printf("alpha histogram (disturbance records):");
  for (int b = 0; b < 10; ++b) std::printf(" [%.1f,%.1f%s %u", b / 10.0, (b + 1) / 10.0, b == 9 ? "]" : ")", alpha_hist[b]);
  std::printf("\nrate over time (10 s bins, B/s):");
  for (const auto& [bin, b] : bytes_per_bin) std::printf(" %llus:%.0f", static_cast<unsigned long long>(bin * 10), d(b) / 10.0);
  std::printf("\n");
  return recovery_status(log);
}

int log_run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"missing subcommand (dump, stats, size-bench)"};
  const std::string& sub = args[0];
  if (sub == "size-bench") return run_log_size_bench(std::vector<std::string>(args.begin() + 1, args.end()));
  if (sub != "dump" && sub != "stats") throw UsageError{"unknown subcommand '" + sub + "' (dump, stats, size-bench)"};
  std::string path;
  bool json = false;
  rvp::logfile::LoadOptions load;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--json" && sub == "dump") json = true;
    else if (args[i] == "--boot") {
      if (i + 1 >= args.size()) throw UsageError{"--boot needs a value"};
      load = parse_boot_option("--boot", args[++i]);
    }
    else if (!args[i].empty() && args[i][0] == '-') throw UsageError{"unknown option '" + args[i] + "'"};
    else if (path.empty()) path = args[i];
    else throw UsageError{"only one LOG, got a second: '" + args[i] + "'"};
  }
  if (path.empty()) throw UsageError{"missing LOG (an onboard.rvlog file)"};
  try {
    return sub == "dump" ? dump(path, json, load) : stats(path, load);
  } catch (const rvp::logfile::LogFileError& e) {
    std::cerr << "rvplayer log " << sub << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

const Command& log_command() {
  static const Command c{"log", "on-board logs: dump, stats; size-bench of the adaptive logger", log_help, log_run};
  return c;
}

}  // namespace rvp::cli
