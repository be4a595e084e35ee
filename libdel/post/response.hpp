#pragma once
// Response metrics of a sampled oscillation (docs/method.md section 8): its extrema, the amplitude
// envelope they give, and the exponential growth rate of that envelope with a confidence interval.
#include <span>
#include <vector>

namespace del::post {

/// One amplitude sample of the envelope: half the swing between two consecutive extrema,
/// placed at the mid-time of the swing. Half-swings are blind to a constant or slowly varying
/// offset (a static deflection), and for x = A e^{s t} cos(w t) their logarithm grows with slope
/// s exactly, so the growth fit needs no detrending.
struct EnvelopePoint {
  double time;
  double amplitude;
};

/// Alternating extrema of x(t), found with hysteresis (a reversal of 30 % of the previous swing
/// confirms an extremum, so noise on a crest does not split it) and refined by a parabola
/// through the three samples around each; then half-swings between consecutive extrema. Extrema smaller than
/// `noise_floor` times the largest swing are ignored (round-off wiggles of a quiet signal).
std::vector<EnvelopePoint> envelope(std::span<const double> t, std::span<const double> x, double noise_floor = 1e-9);

/// Weighted least-squares fit log(a) = c + s t over envelope points (weights a^2: a fixed-size
/// amplitude error matters more on small amplitudes).
struct GrowthFit {
  double rate = 0;           ///< s, 1/s (positive: growing)
  double std_error = 0;      ///< standard error of s, 1/s
  double lo = 0, hi = 0;     ///< confidence interval of s at the requested level, 1/s
  double amplitude_end = 0;  ///< fitted amplitude at the last point
  int n_points = 0;
  double t_first = 0, t_last = 0;
};
GrowthFit fit_growth(std::span<const EnvelopePoint> pts, double confidence = 0.95);

/// Local maxima of an envelope (with the same hysteresis as the extrema of a signal): the crests
/// of a beating response.
std::vector<EnvelopePoint> envelope_crests(std::span<const EnvelopePoint> env);

/// Two-sided Student-t quantile t_{(1+p)/2, dof}: Cornish-Fisher expansion about the normal
/// quantile (Abramowitz & Stegun 26.7.5), accurate to better than 1e-3 for dof >= 3; exact
/// values for dof 1 and 2.
double student_t_quantile(double p, int dof);
/// Standard normal quantile (Acklam's rational approximation, relative error < 1.2e-9).
double normal_quantile(double p);

/// Dominant period of x(t) from the mean spacing of its extrema (s); 0 when fewer than 3.
double mean_period(std::span<const double> t, std::span<const double> x);

}  // namespace del::post
