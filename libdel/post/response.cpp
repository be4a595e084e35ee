#include "libdel/post/response.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "libdel/core/error.hpp"

namespace del::post {
namespace {

struct Extremum {
  double time, value;
};

// Extrema of the sampled signal by a zigzag with hysteresis: a maximum is accepted only once the
// signal has fallen below it by more than `reversal` times the previous swing (and likewise for
// minima). Noise near a flat crest then cannot create spurious pairs of extrema, while the
// threshold follows the amplitude as it grows or decays by decades. Each accepted extremum is
// refined by the parabola through its sample and the two beside it.
std::vector<Extremum> extrema(std::span<const double> t, std::span<const double> x, double reversal = 0.3) {
  std::vector<Extremum> out;
  const std::size_t n = x.size();
  if (n < 3) return out;
  // First threshold: from the range of the opening stretch of the signal.
  const std::size_t n0 = std::max<std::size_t>(3, n / 20);
  const auto [mn, mx] = std::minmax_element(x.begin(), x.begin() + static_cast<long>(std::min(n, n0)));
  double threshold = reversal * (*mx - *mn);
  if (!(threshold > 0)) threshold = 1e-300;
  auto refine = [&](std::size_t i) {
    if (i == 0 || i + 1 >= n) return Extremum{t[i], x[i]};
    const double t0 = t[i - 1], t1 = t[i], t2 = t[i + 1];
    const double y0 = x[i - 1], y1 = x[i], y2 = x[i + 1];
    const double denom = (t0 - t1) * (t0 - t2) * (t1 - t2);
    const double a = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / denom;
    const double b = (t2 * t2 * (y0 - y1) + t1 * t1 * (y2 - y0) + t0 * t0 * (y1 - y2)) / denom;
    if (a == 0) return Extremum{t1, y1};
    const double tv = -b / (2 * a);
    if (tv < t0 || tv > t2) return Extremum{t1, y1};
    return Extremum{tv, y1 + a * (tv * tv - t1 * t1) + b * (tv - t1)};
  };
  // Direction of the first move decides whether a maximum or a minimum comes first.
  std::size_t cand = 0;
  int dir = 0;  // +1 looking for a maximum, -1 for a minimum
  for (std::size_t i = 1; i < n; ++i) {
    if (dir == 0) {
      if (std::abs(x[i] - x[0]) > threshold) dir = x[i] > x[0] ? +1 : -1, cand = i;
      continue;
    }
    if ((dir > 0 && x[i] > x[cand]) || (dir < 0 && x[i] < x[cand])) {
      cand = i;
    } else if (std::abs(x[cand] - x[i]) > threshold) {
      const Extremum e = refine(cand);
      if (!out.empty()) threshold = reversal * std::abs(e.value - out.back().value);
      out.push_back(e);
      dir = -dir;
      cand = i;
    }
  }
  return out;
}

}  // namespace

std::vector<EnvelopePoint> envelope(std::span<const double> t, std::span<const double> x, double noise_floor) {
  DEL_REQUIRE(t.size() == x.size(), "envelope: " << t.size() << " times but " << x.size() << " values");
  const auto ex = extrema(t, x);
  std::vector<EnvelopePoint> pts;
  double largest = 0;
  for (std::size_t i = 1; i < ex.size(); ++i) largest = std::max(largest, std::abs(ex[i].value - ex[i - 1].value));
  for (std::size_t i = 1; i < ex.size(); ++i) {
    const double swing = std::abs(ex[i].value - ex[i - 1].value);
    if (swing <= noise_floor * largest) continue;
    pts.push_back({0.5 * (ex[i].time + ex[i - 1].time), 0.5 * swing});
  }
  return pts;
}

double normal_quantile(double p) {
  DEL_REQUIRE(p > 0 && p < 1, "normal quantile of p = " << p);
  // P. J. Acklam, "An algorithm for computing the inverse normal cumulative distribution function".
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  const double plow = 0.02425;
  if (p < plow) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - plow) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

double student_t_quantile(double p, int dof) {
  DEL_REQUIRE(dof >= 1, "Student t quantile needs at least one degree of freedom");
  const double pp = 0.5 * (1 + p);  // two-sided level -> upper quantile
  if (dof == 1) return std::tan(std::numbers::pi * (pp - 0.5));
  if (dof == 2) {
    const double a = 4 * pp * (1 - pp);
    return 2 * (pp - 0.5) * std::sqrt(2 / a);
  }
  const double z = normal_quantile(pp), z2 = z * z, n = dof;
  const double g1 = (z2 + 1) * z / 4;
  const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
  const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
  const double g4 = ((((79 * z2 + 776) * z2 + 1482) * z2 - 1920) * z2 - 945) * z / 92160;
  return z + g1 / n + g2 / (n * n) + g3 / (n * n * n) + g4 / (n * n * n * n);
}

GrowthFit fit_growth(std::span<const EnvelopePoint> pts, double confidence) {
  GrowthFit f;
  f.n_points = static_cast<int>(pts.size());
  if (pts.size() < 2) return f;
  // Weighted least squares: an amplitude error of fixed size (noise, round-off) perturbs log(a)
  // by error/a, so each point is weighted by a^2 (normalised by the largest).
  double amax = 0;
  for (const auto& p : pts) amax = std::max(amax, p.amplitude);
  double sw = 0, st = 0, sy = 0;
  for (const auto& p : pts) {
    const double w = (p.amplitude / amax) * (p.amplitude / amax);
    sw += w, st += w * p.time, sy += w * std::log(p.amplitude);
  }
  const double tm = st / sw, ym = sy / sw;
  double stt = 0, sty = 0;
  for (const auto& p : pts) {
    const double w = (p.amplitude / amax) * (p.amplitude / amax);
    stt += w * (p.time - tm) * (p.time - tm);
    sty += w * (p.time - tm) * (std::log(p.amplitude) - ym);
  }
  f.rate = sty / stt;
  const double c = ym - f.rate * tm;
  f.t_first = pts.front().time;
  f.t_last = pts.back().time;
  f.amplitude_end = std::exp(c + f.rate * f.t_last);
  if (pts.size() >= 3) {
    const double n = static_cast<double>(pts.size());
    double sse = 0;
    for (const auto& p : pts) {
      const double w = (p.amplitude / amax) * (p.amplitude / amax);
      const double r = std::log(p.amplitude) - (c + f.rate * p.time);
      sse += w * r * r;
    }
    f.std_error = std::sqrt(sse / (n - 2) / stt);
    const double q = student_t_quantile(confidence, static_cast<int>(pts.size()) - 2);
    f.lo = f.rate - q * f.std_error;
    f.hi = f.rate + q * f.std_error;
  } else {
    // Two points fix a slope but say nothing of its uncertainty.
    f.std_error = INFINITY;
    f.lo = -INFINITY;
    f.hi = INFINITY;
  }
  return f;
}

std::vector<EnvelopePoint> envelope_crests(std::span<const EnvelopePoint> env) {
  std::vector<double> t, a;
  for (const auto& p : env) t.push_back(p.time), a.push_back(p.amplitude);
  std::vector<EnvelopePoint> out;
  const auto ex = extrema(t, a);
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const bool is_max =
        (i > 0 && ex[i].value > ex[i - 1].value) || (i + 1 < ex.size() && ex[i].value > ex[i + 1].value);
    if (is_max) out.push_back({ex[i].time, ex[i].value});
  }
  return out;
}

double mean_period(std::span<const double> t, std::span<const double> x) {
  const auto ex = extrema(t, x);
  if (ex.size() < 3) return 0;
  // Consecutive extrema are half a period apart.
  return 2 * (ex.back().time - ex.front().time) / static_cast<double>(ex.size() - 1);
}

}  // namespace del::post
