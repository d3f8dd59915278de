// Second-derivative start time on synthetic replay-error curves with a known onset.
#include "host_tools/forensics/start_time.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_tools/forensics/search_rng.hpp"

namespace rvp::forensics {
namespace {

constexpr double kFs = 25.0;  // state-record rate of the curves (samples / s)

// e(t) = d(t) - ∬b + measurement noise (Eq. 10), b a random-walk bias of the genuine sensor.
struct Curve {
  std::vector<double> t, e;
};

Curve make_curve(double duration_s, uint64_t seed, double noise_m,
                 const std::function<double(double)>& injected) {
  SearchRng rng(seed);
  Curve c;
  double bias = 0.02, v = 0.0, p = 0.0;
  const double dt = 1.0 / kFs;
  for (double t = 0.0; t < duration_s; t += dt) {
    bias += 0.01 * (rng.uniform() - 0.5);
    v += bias * dt;
    p += v * dt;
    c.t.push_back(t);
    c.e.push_back(injected(t) - p + noise_m * (rng.uniform() - 0.5));
  }
  return c;
}

TEST(StartTime, GradualRampOnsetWithinAFewSamples) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const double t0 = 20.0;
    const Curve c = make_curve(40.0, seed, 0.05, [&](double t) { return t > t0 ? 0.3 * (t - t0) : 0.0; });
    const StartTimeAnalysis a = detect_start_time(c.t, c.e, 38.0);
    ASSERT_TRUE(a.start_s.has_value()) << "seed " << seed;
    EXPECT_NEAR(*a.start_s, t0, 3.0 / kFs) << "seed " << seed;
    EXPECT_GT(a.peak, a.threshold);
  }
}

TEST(StartTime, SlowGradualDriftStillFound) {
  // 0.1 m/s drag: the surge is c·f_s small, but b is smaller still.
  const double t0 = 12.5;
  const Curve c = make_curve(30.0, 7, 0.02, [&](double t) { return t > t0 ? 0.1 * (t - t0) : 0.0; });
  const StartTimeAnalysis a = detect_start_time(c.t, c.e, -1.0);
  ASSERT_TRUE(a.start_s.has_value());
  EXPECT_NEAR(*a.start_s, t0, 4.0 / kFs);
}

TEST(StartTime, ShortSpoofStepIsFoundAtTheDoubletZeroCrossing) {
  const double t0 = 16.0;
  const Curve c = make_curve(30.0, 4, 0.05, [&](double t) { return (t > t0 && t < t0 + 1.0) ? 3.0 : 0.0; });
  StartTimeOptions o;
  const StartTimeAnalysis a = detect_start_time(c.t, c.e, 25.0, o);
  ASSERT_TRUE(a.start_s.has_value());
  EXPECT_TRUE(a.step);
  EXPECT_NEAR(*a.start_s, t0, 3.0 / kFs);
}

TEST(StartTime, AccidentSpikeInsideGuardIsIgnored) {
  const double t0 = 10.0;
  Curve c = make_curve(30.0, 5, 0.05, [&](double t) { return t > t0 ? 0.2 * (t - t0) : 0.0; });
  for (size_t i = 0; i < c.t.size(); ++i) {
    if (c.t[i] > 29.5) c.e[i] += 200.0;  // impact
  }
  const StartTimeAnalysis a = detect_start_time(c.t, c.e, 29.6);
  ASSERT_TRUE(a.start_s.has_value());
  EXPECT_NEAR(*a.start_s, t0, 3.0 / kFs);
}

// A ramp whose slope later changes back a little (a gradual spoof the vehicle reacts to) makes an
// opposite lobe of ë within two windows. Above half the first lobe but not itself significant, it
// is no step's second lobe (a step's lobes are equally large): the onset stays at the kink.
TEST(StartTime, InsignificantOppositeLobeAfterARampIsNoStep) {
  const double t0 = 15.0, t1 = 16.0;
  const Curve c = make_curve(30.0, 8, 0.15, [&](double t) {
    return (t > t0 ? 0.3 * (t - t0) : 0.0) - (t > t1 ? 0.1 * (t - t1) : 0.0);
  });
  StartTimeOptions o;  // as the diagnosis runs it: no threshold relative to the largest peak
  o.smooth_s = 0.6;
  o.rel_peak = 0.0;
  o.k_sigma = 6.0;
  const StartTimeAnalysis a = detect_start_time(c.t, c.e, 28.0, o);
  ASSERT_TRUE(a.start_s.has_value());
  EXPECT_FALSE(a.step);
  EXPECT_NEAR(*a.start_s, t0, 3.0 / kFs);
}

// A step whose second lobe falls beyond the analysed span (an onset just before the smoothing
// edge at the accident) is cut off: no start from this window; the same step with room after it
// is placed at its onset.
TEST(StartTime, OnsetCutByTheEdgeIsNotPlaced) {
  const double t0 = 20.0;
  const Curve c = make_curve(30.0, 7, 0.05, [&](double t) { return t > t0 ? 3.0 : 0.0; });
  StartTimeOptions o;
  o.guard_s = 0.0;
  const double edge_s = 2.5 * o.smooth_s;  // 2 w + h samples
  const StartTimeAnalysis cut = detect_start_time(c.t, c.e, t0 + edge_s - 0.2, o);
  EXPECT_FALSE(cut.start_s.has_value()) << *cut.start_s;
  const StartTimeAnalysis room = detect_start_time(c.t, c.e, t0 + 3.0 * edge_s, o);
  ASSERT_TRUE(room.start_s.has_value());
  EXPECT_NEAR(*room.start_s, t0, 3.0 / kFs);
}

TEST(StartTime, CurvesHaveTheInputLength) {
  const Curve c = make_curve(10.0, 6, 0.05, [](double) { return 0.0; });
  const StartTimeAnalysis a = detect_start_time(c.t, c.e, -1.0);
  EXPECT_EQ(a.error_smooth.size(), c.t.size());
  EXPECT_EQ(a.second_deriv.size(), c.t.size());
  const StartTimeAnalysis cut = detect_start_time(c.t, c.e, 8.0);
  ASSERT_FALSE(cut.t_s.empty());  // up to 8 s - guard 1 s
  EXPECT_LE(cut.t_s.back(), 7.0 + 1e-9);
  EXPECT_GT(cut.t_s.back(), 7.0 - 1.5 / kFs);
}

}  // namespace
}  // namespace rvp::forensics
