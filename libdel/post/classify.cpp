#include "libdel/post/classify.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "libdel/core/error.hpp"

namespace del::post {
namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// The envelope points to fit inside [t0, t1]. A response of two close modes beats: its
// half-swing envelope rises and falls with the beat period, and a fit over part of a beat would
// report growth or decay that is not there. When the envelope is modulated (two or more crests,
// found with hysteresis, with troughs at least 20 % below them), the fit uses the crests instead
// (the envelope of the envelope), which for beating of steady modes is flat; at least three
// crests are used, reaching back before the window (not before `t_min`) when it holds fewer.
std::vector<EnvelopePoint> fit_points(const std::vector<EnvelopePoint>& env, double t0, double t1, double t_min,
                                      bool& beating) {
  std::vector<EnvelopePoint> win, all;
  for (const auto& p : env) {
    if (p.time >= t0 && p.time <= t1) win.push_back(p);
    if (p.time >= t_min && p.time <= t1) all.push_back(p);
  }
  beating = false;
  const auto crests = envelope_crests(win);
  if (crests.size() < 2) return win;
  double lowest = INFINITY, highest = 0;
  for (const auto& p : win) {
    if (p.time < crests.front().time || p.time > crests.back().time) continue;
    lowest = std::min(lowest, p.amplitude);
    highest = std::max(highest, p.amplitude);
  }
  if (!(lowest < 0.8 * highest)) return win;
  beating = true;
  auto all_crests = envelope_crests(all);
  std::vector<EnvelopePoint> use;
  for (const auto& c : all_crests)
    if (c.time >= t0) use.push_back(c);
  const std::size_t before = all_crests.size() - use.size();
  const std::size_t extra = use.size() < 3 ? std::min(before, 3 - use.size()) : 0;
  use.insert(use.begin(), all_crests.begin() + static_cast<long>(before - extra),
             all_crests.begin() + static_cast<long>(before));
  return use;
}

SignalGrowth growth_in(const std::vector<EnvelopePoint>& env, double t0, double t1, double t_min, double period,
                       double confidence, bool* beating = nullptr) {
  SignalGrowth g;
  bool beat = false;
  const auto pts = fit_points(env, t0, t1, t_min, beat);
  if (beating) *beating = beat;
  g.fit = fit_growth(pts, confidence);
  const double s = g.fit.rate;
  g.per_cycle = std::expm1(s * period);
  g.per_cycle_lo = std::expm1(g.fit.lo * period);
  g.per_cycle_hi = std::expm1(g.fit.hi * period);
  const double omega = 2 * std::numbers::pi / period;
  g.damping_ratio = -s / omega;
  g.log_decrement = -s * period;
  g.amplitude = g.fit.amplitude_end;
  return g;
}

// End of the start-up transient, from the data: the kick excites higher modes too, and while
// they ring the half-swings do not yet change by a smooth ratio. The transient ends at least one
// cycle after the start and lasts while the ratio of swings one cycle apart (blind to an offset
// between maxima and minima) jumps by more than 10 % from one half-swing to the next; a steady
// growth, decay or saturation changes that ratio smoothly and is not transient. Never beyond
// the first third of the record.
double transient_end(const std::vector<EnvelopePoint>& env, double t_start, double t_end, double period) {
  const double limit = t_start + (t_end - t_start) / 3;
  double te = std::min(t_start + period, limit);
  std::vector<double> ratio;
  for (std::size_t i = 2; i < env.size(); ++i) ratio.push_back(env[i].amplitude / env[i - 2].amplitude);
  for (std::size_t i = 1; i < ratio.size() && env[i + 2].time <= limit; ++i)
    if (std::abs(ratio[i] - ratio[i - 1]) > 0.1 * ratio[i - 1]) te = std::max(te, env[i + 2].time);
  return te;
}

// Mean energy share of each mode over [t0, t1], largest first.
std::vector<std::pair<std::string, double>> shares(const ModalEnergies& m, double t0, double t1) {
  const std::size_t k = m.n_modes();
  std::vector<double> sum(k, 0.0);
  for (std::size_t i = 0; i < m.time.size(); ++i) {
    if (m.time[i] < t0 || m.time[i] > t1) continue;
    for (std::size_t j = 0; j < k; ++j) sum[j] += m.energy[i * k + j];
  }
  double total = 0;
  for (double s : sum) total += s;
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t j = 0; j < k; ++j) out.emplace_back(m.labels[j], total > 0 ? sum[j] / total : 0.0);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

double share_of(const std::vector<std::pair<std::string, double>>& s, const std::string& label) {
  for (const auto& [l, v] : s)
    if (l == label) return v;
  return 0.0;
}

}  // namespace

Verdict classify(std::span<const double> time, std::span<const double> plunge, std::span<const double> pitch,
                 const ModalEnergies* modal, const ClassifyOptions& opts) {
  DEL_REQUIRE(time.size() == plunge.size() && time.size() == pitch.size(),
              "classify: time, plunge and pitch must have the same length");
  DEL_REQUIRE(opts.window_cycles >= 2, "classify: the window must span at least 2 cycles");
  Verdict v;
  if (time.size() < 8) {
    v.cls = "undecided";
    v.notes.push_back("fewer than 8 samples: nothing to analyse");
    return v;
  }
  v.period = opts.period > 0 ? opts.period : mean_period(time, plunge);
  if (!(v.period > 0)) {
    v.cls = "undecided";
    v.notes.push_back("the plunge has fewer than three extrema: no cycle to measure yet");
    return v;
  }
  v.frequency = 1 / v.period;
  v.window_end = time.back();
  const auto env_plunge = envelope(time, plunge), env_pitch = envelope(time, pitch);
  v.transient_end = transient_end(env_plunge, time.front(), v.window_end, v.period);
  v.window_start = std::max(v.transient_end, v.window_end - opts.window_cycles * v.period);
  bool beating = false;
  const double te = v.transient_end;
  v.plunge = growth_in(env_plunge, v.window_start, v.window_end, te, v.period, opts.confidence, &beating);
  v.pitch = growth_in(env_pitch, v.window_start, v.window_end, te, v.period, opts.confidence);
  v.plunge_early = growth_in(env_plunge, te, v.window_start, te, v.period, opts.confidence);
  if (beating) {
    v.beating = true;
    v.notes.push_back("the envelope beats (close modes): growth fitted to the envelope's crests");
  }

  std::vector<std::pair<std::string, double>> early;
  if (modal && modal->n_modes() > 0) {
    v.dominant = shares(*modal, v.window_start, v.window_end);
    // Before the window, from the end of the first cycle: the mode the kick started.
    early = shares(*modal, time.front() + v.period, v.window_start);
    const double b1 = share_of(v.dominant, "1B"), t1 = share_of(v.dominant, "1T");
    v.bending_torsion = b1 > opts.coupled_share && t1 > opts.coupled_share;
    v.single_dof = !v.dominant.empty() && v.dominant.front().second > opts.sdof_share;
    while (v.dominant.size() > 1 && v.dominant.back().second < 0.05) v.dominant.pop_back();
  }

  // What decides the class: with modal velocities, each mode that carries energy in the window
  // is a clean single-frequency signal, and the fastest-growing of them governs (it will take the
  // energy); without them, the tip plunge (whose envelope mixes the modes).
  const SignalGrowth* g = &v.plunge;
  std::vector<EnvelopePoint> governing_env = env_plunge;
  if (modal && !modal->velocity.empty()) {
    const std::size_t k = modal->n_modes(), n = modal->time.size();
    for (const auto& [label, share] : v.dominant) {
      const std::size_t j = static_cast<std::size_t>(std::find(modal->labels.begin(), modal->labels.end(), label) -
                                                     modal->labels.begin());
      std::vector<double> eta(n);
      for (std::size_t i = 0; i < n; ++i) eta[i] = modal->velocity[i * k + j];
      auto env = envelope(modal->time, eta);
      ModeGrowth mg{label, share, growth_in(env, v.window_start, v.window_end, te, v.period, opts.confidence)};
      v.modes.push_back(mg);
      if (v.governing.empty() || (mg.growth.fit.n_points >= 4 && mg.growth.per_cycle > g->per_cycle)) {
        v.governing = label;
        governing_env = std::move(env);
      }
    }
    for (const auto& mg : v.modes)
      if (mg.label == v.governing) g = &mg.growth;
  }

  const double tol = opts.neutral_per_cycle;
  if (g->fit.n_points < 4) {
    v.cls = "undecided";
    v.more_cycles = opts.window_cycles;
    v.notes.push_back("fewer than 4 half-cycles in the window");
  } else {
    // Per-cycle growth is near-linear in s here; its standard error maps through the slope.
    const double se = g->fit.std_error * v.period * (1 + g->per_cycle);
    const double hw = 0.5 * (g->per_cycle_hi - g->per_cycle_lo);
    if (g->per_cycle_lo >= -tol && g->per_cycle_hi <= tol) {
      v.cls = "neutral";
      v.confidence = se > 0 ? normal_cdf((tol - std::abs(g->per_cycle)) / se) : 1.0;
    } else if (g->per_cycle_hi < 0) {
      v.cls = "stable";
      v.confidence = se > 0 ? normal_cdf(-g->per_cycle / se) : 1.0;
    } else if (g->per_cycle_lo > 0) {
      v.cls = "unstable";
      v.confidence = se > 0 ? normal_cdf(g->per_cycle / se) : 1.0;
    } else {
      v.cls = "undecided";
      v.confidence =
          se > 0 ? std::max({normal_cdf(std::abs(g->per_cycle) / se), normal_cdf((tol - std::abs(g->per_cycle)) / se)})
                 : 0.0;
      // The interval of a regression slope over n equally spaced points shrinks like n^{-3/2}:
      // find the window that brings it below what decides (exclude zero, or fit in the band).
      const double need = std::max(std::abs(g->per_cycle), tol - std::abs(g->per_cycle));
      const double n = g->fit.n_points;
      const double n_needed = need > 0 ? n * std::pow(hw / need, 2.0 / 3.0) : INFINITY;
      const double points_per_cycle = n / std::max(1e-300, (g->fit.t_last - g->fit.t_first) / v.period);
      v.more_cycles = std::max(1.0, (n_needed - n) / points_per_cycle);
    }
  }

  // A limit cycle is a constant amplitude reached after a change: the amplitude grew or decayed
  // before the window, or the energy moved to another mode.
  if (v.cls == "neutral") {
    // The amplitude changed if, after the first cycle, it strayed from its final value by more
    // than 10 %. (From the first cycle, not from the transient's end: a fast approach to a
    // limit cycle from above is itself a jump of the swing ratio.)
    const double t_from = time.front() + v.period;
    double stray = 0;
    for (const auto& p : governing_env)
      if (p.time >= t_from && p.time < v.window_start && g->amplitude > 0)
        stray = std::max(stray, std::abs(std::log(p.amplitude / g->amplitude)));
    const bool amplitude_changed = stray > std::log(1.1);
    const bool mode_changed = !early.empty() && !v.dominant.empty() && early.front().first != v.dominant.front().first;
    if (amplitude_changed || mode_changed) {
      v.cls = "lco";
      v.notes.push_back(amplitude_changed ? "amplitude settled after changing before the window"
                                          : "dominant mode changed from " + early.front().first);
    }
  }
  const bool second_bending_holds = !v.dominant.empty() && v.dominant.front().first == "2B";
  v.chimney = second_bending_holds && share_of(early, "1B") > share_of(v.dominant, "1B") &&
              (v.cls == "neutral" || v.cls == "lco");
  if (v.chimney) v.notes.push_back("second-bending steady state after the first-bending kick decayed");
  return v;
}

nlohmann::json to_json(const Verdict& v, const ClassifyOptions& opts) {
  auto growth = [](const SignalGrowth& g) {
    return nlohmann::json{
        {"growth_rate_per_s", g.fit.rate},  {"growth_rate_interval_per_s", {g.fit.lo, g.fit.hi}},
        {"growth_per_cycle", g.per_cycle},  {"growth_per_cycle_interval", {g.per_cycle_lo, g.per_cycle_hi}},
        {"damping_ratio", g.damping_ratio}, {"log_decrement", g.log_decrement},
        {"amplitude", g.amplitude},         {"half_cycles", g.fit.n_points}};
  };
  nlohmann::json j;
  j["class"] = v.cls;
  j["confidence"] = v.confidence;
  j["confidence_level_of_intervals"] = opts.confidence;
  j["frequency_hz"] = v.frequency;
  j["period_s"] = v.period;
  j["window_s"] = {v.window_start, v.window_end};
  j["transient_end_s"] = v.transient_end;
  j["thresholds"] = {{"window_cycles", opts.window_cycles},
                     {"neutral_per_cycle", opts.neutral_per_cycle},
                     {"coupled_share", opts.coupled_share},
                     {"sdof_share", opts.sdof_share}};
  j["plunge_m"] = growth(v.plunge);
  j["pitch_rad"] = growth(v.pitch);
  j["plunge_before_window_m"] = growth(v.plunge_early);
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : v.modes)
    modes.push_back({{"mode", m.label}, {"energy_share", m.share}, {"velocity", growth(m.growth)}});
  j["modes"] = modes;
  j["governing"] = v.governing.empty() ? std::string("tip_plunge") : "mode " + v.governing;
  if (v.cls == "undecided") j["more_cycles_to_decide"] = v.more_cycles;
  nlohmann::json dom = nlohmann::json::array();
  for (const auto& [label, share] : v.dominant) dom.push_back({{"mode", label}, {"energy_share", share}});
  j["dominant_modes"] = dom;
  j["flags"] = {{"bending_torsion", v.bending_torsion},
                {"chimney", v.chimney},
                {"single_dof", v.single_dof},
                {"beating", v.beating}};
  j["notes"] = v.notes;
  // JSON has no infinity: intervals without enough points come out as null.
  return j;
}

}  // namespace del::post
