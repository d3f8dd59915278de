// Spoofing start time by second-derivative analysis of the replay error (paper §IV-B,
// Eq. 7-15). With a genuine sensor replayed against a spoofed one, the replay error is
// e(t) = d(t) - ∬b: the drift of the genuine sensor's intrinsic error b plus the injected offset
// d. Differentiating twice undoes the drift (ë = -b, small) while the onset of d makes ė
// discontinuous, so ë has a surge of about c·f_s at t0 (Eq. 14-15): the first significant peak of
// |ë| before the accident is the start time.
//
// Discrete implementation: the error (uniformly sampled) is smoothed by a triangular window
// (two box passes of smooth_s), then ë is a central second difference with spacing smooth_s / 2.
// ë is taken relative to a slow baseline (running median over six windows: b wanders), and a peak is significant
// when that surge exceeds max(median + k·σ, rel·max|ë|) (σ from the median
// absolute deviation); samples within guard_s of the accident and the first skip_s are ignored
// (crash impact, replay start transient). The start time is the local maximum of the first
// excursion above the threshold; none when that excursion runs into the guard/edge (cut off, it
// cannot be placed). For a ramp (gradual spoofing) that peak sits at t0. A step
// (short spoofing) makes a doublet (+ then - lobe, ė being an impulse): when an opposite lobe of at
// least half the size, itself above the threshold, follows within two windows, the onset is the
// zero crossing between them (a step's lobes are equally large; an insignificant one after a ramp
// is no step, and the onset stays at the ramp's kink).
// The window trades resolution for noise: the peak of a kink is c / window high while smoothed
// noise falls faster, and symmetric smoothing keeps the peak at t0.
//
// Host only. Complexity O(n); allocates the output curves.
#pragma once
#include <optional>
#include <vector>

namespace rvp::forensics {

struct StartTimeOptions {
  double smooth_s = 1.0;
  double k_sigma = 6.0;
  double rel_peak = 0.5;
  double guard_s = 1.0;   // ignore this long before t_accident_s
  double skip_s = 1.0;    // ignore the first seconds of the curve
};

struct StartTimeAnalysis {
  std::vector<double> t_s;            // the analysed part: up to t_accident_s - guard_s
  std::vector<double> error_smooth;   // smoothed e(t)
  std::vector<double> second_deriv;   // ë(t), same length (0 where undefined)
  double threshold = 0.0;
  std::optional<double> start_s;      // detected onset
  double peak = 0.0;                  // |ë| at the first lobe
  bool step = false;                  // onset found as a step (doublet)
};

// t_s ascending and (close to) uniformly spaced; error the same length. t_accident_s < 0: none.
StartTimeAnalysis detect_start_time(const std::vector<double>& t_s, const std::vector<double>& error,
                                    double t_accident_s, const StartTimeOptions& options = {});

}  // namespace rvp::forensics
