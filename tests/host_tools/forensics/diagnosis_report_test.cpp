// report.json is well-formed JSON (parsed by libprotobuf's JSON parser) and, like report.html,
// carries the verdict; the HTML is self-contained (inline SVG, no external references).
#include "host_tools/report/diagnosis_report.hpp"

#include <gtest/gtest.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

namespace rvp::forensics {
namespace {

Diagnosis synthetic_diagnosis() {
  Diagnosis d;
  d.kind = DiagnosisKind::kRootCause;
  d.verdict = "root cause: parameter update PSC_VELXY_P 2.0→19 at t=9.0 s";
  d.vanilla_reproduced = true;
  d.events = {{6.0, "parameter update WPNAV_ACCEL 100.0→150"}, {9.0, "parameter update PSC_VELXY_P 2.0→19"}};
  d.thresholds = {{"FS_CRASH_ANGLE", 30.0, 0.0, 180.0, 30.0}};
  RootCauseSolution s;
  s.disabled_events = {1};
  s.thresholds = {30.0};
  s.f1 = 1.0;
  d.search.verdict = RootCauseVerdict::kRootCause;
  d.search.minimal = {s};
  d.search.front = {s};
  GenerationStats g;
  g.evaluations = 4;
  g.feasible = 1;
  g.front = {{1.0, 0.0, 0.0}};
  d.search.history = {g};
  d.replays = 5;
  for (int i = 0; i < 50; ++i) {
    replay::ReplaySample rs;
    rs.t_us = static_cast<uint64_t>(i) * 100000u;
    rs.state.pos_ned_m[0] = static_cast<float>(i);
    d.vanilla.trace.push_back(rs);
  }
  SpoofedSensor sp;
  sp.sensor = ScgSensor::kGps;
  sp.start_s = 2.0;
  sp.analysis.t_s = {0.0, 1.0, 2.0, 3.0};
  sp.analysis.error_smooth = {0.0, 0.0, 0.1, 0.4};
  sp.analysis.second_deriv = {0.0, 0.0, 0.3, 0.0};
  sp.analysis.start_s = 2.0;
  sp.analysis.peak = 0.3;
  sp.analysis.threshold = 0.2;
  sp.curve = "GPS north - IMU track north";
  sp.curve_unit = "m";
  sp.smooth_s = 1.0;
  SpoofedSensor unplaced = sp;  // a second spoofed sensor whose onset no curve places
  unplaced.sensor = ScgSensor::kBaro;
  unplaced.start_s.reset();
  unplaced.analysis.start_s.reset();
  d.spoofed = {sp, unplaced};
  return d;
}

TEST(DiagnosisReport, JsonIsWellFormedAndHasTheVerdict) {
  const std::string json = report::diagnosis_json(synthetic_diagnosis());
  google::protobuf::Struct parsed;
  const auto status = google::protobuf::util::JsonStringToMessage(json, &parsed);
  ASSERT_TRUE(status.ok()) << status.ToString() << "\n" << json;
  ASSERT_TRUE(parsed.fields().count("verdict"));
  EXPECT_EQ(parsed.fields().at("verdict").string_value(), "root cause: parameter update PSC_VELXY_P 2.0→19 at t=9.0 s");
  EXPECT_EQ(parsed.fields().at("search").struct_value().fields().at("minimal").list_value().values_size(), 1);
}

// The start time comes with what placed it: the curve, its unit and smoothing, the shape found
// and how far above its threshold the peak was; a sensor without an onset has none.
TEST(DiagnosisReport, SpoofingStartTimeCarriesItsEvidence) {
  const std::string json = report::diagnosis_json(synthetic_diagnosis());
  google::protobuf::Struct parsed;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &parsed).ok()) << json;
  const auto& spoofed = parsed.fields().at("spoofed").list_value();
  ASSERT_EQ(spoofed.values_size(), 2);
  const auto& ev = spoofed.values(0).struct_value().fields().at("start_evidence").struct_value().fields();
  EXPECT_EQ(ev.at("curve").string_value(), "GPS north - IMU track north");
  EXPECT_EQ(ev.at("unit").string_value(), "m");
  EXPECT_EQ(ev.at("smooth_s").number_value(), 1.0);
  EXPECT_EQ(ev.at("shape").string_value(), "kink");
  EXPECT_DOUBLE_EQ(ev.at("peak").number_value() / ev.at("threshold").number_value(), 1.5);
  EXPECT_TRUE(spoofed.values(1).struct_value().fields().at("start_evidence").has_null_value());

  replay::ReplayInput in;
  const std::string html = report::diagnosis_html(synthetic_diagnosis(), in, "log");
  EXPECT_NE(html.find("GPS: onset at t=2 s from GPS north - IMU track north smoothed over 1 s"), std::string::npos);
  EXPECT_NE(html.find("(1.5x)"), std::string::npos);
  EXPECT_NE(html.find("Baro: no onset placed"), std::string::npos);
  EXPECT_NE(html.find("Second derivative of e (m/s^2)"), std::string::npos);
}

TEST(DiagnosisReport, HtmlIsSelfContainedWithPlotsAndVerdict) {
  replay::ReplayInput in;
  const std::string html = report::diagnosis_html(synthetic_diagnosis(), in, "out/mot/onboard.rvlog");
  EXPECT_NE(html.find("root cause: parameter update PSC_VELXY_P"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("Second derivative"), std::string::npos);
  EXPECT_NE(html.find("NSGA-II"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);  // no XML prolog inside HTML
  EXPECT_EQ(html.rfind("</html>\n"), html.size() - 8);
}

}  // namespace
}  // namespace rvp::forensics
