// DiagnosisReport: writes what `rvplayer diagnose` found into DIR/report.json (machine-readable:
// verdict, candidates, Pareto front, search history, validation steps, start times, replay
// counts) and DIR/report.html (self-contained: inline SVG, no scripts, no external files):
// top-view trajectory (recorded vs vanilla replay vs the minimal what-if), recorded vs replayed
// altitude and attitude, the spoofing replay error with its second derivative and the detected
// start time, the NSGA-II search progress and Pareto front, the verdict and the evidence table.
// Output is a pure function of the inputs except the wall time. Host only. Allocates.
#pragma once
#include <string>

#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::report {

std::string diagnosis_json(const rvp::forensics::Diagnosis& d);
std::string diagnosis_html(const rvp::forensics::Diagnosis& d, const rvp::replay::ReplayInput& input,
                           const std::string& log_name);

// Writes both files into dir (created if needed). Throws std::runtime_error on I/O errors.
void write_diagnosis_report(const rvp::forensics::Diagnosis& d, const rvp::replay::ReplayInput& input,
                            const std::string& log_name, const std::string& dir);

}  // namespace rvp::report
