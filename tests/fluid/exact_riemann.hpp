#pragma once
// Exact solution of the 1-D Riemann problem of the Euler equations for a perfect gas
// (Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, 3rd ed., chapter 4:
// Newton iteration for the star pressure, eq. 4.5-4.9, and the sampling of section 4.5).
#include <algorithm>
#include <cmath>

namespace del::fluid::test {

struct Gas1d {
  double rho, u, p;
};

class ExactRiemann {
 public:
  ExactRiemann(Gas1d left, Gas1d right, double gamma) : l_(left), r_(right), g_(gamma) {
    al_ = std::sqrt(g_ * l_.p / l_.rho);
    ar_ = std::sqrt(g_ * r_.p / r_.rho);
    double p = 0.5 * (l_.p + r_.p);  // start (Toro 4.47, arithmetic mean)
    for (int it = 0; it < 100; ++it) {
      double fl, dfl, fr, dfr;
      f(p, l_, al_, fl, dfl);
      f(p, r_, ar_, fr, dfr);
      const double pn = std::max(1e-12, p - (fl + fr + r_.u - l_.u) / (dfl + dfr));
      const bool done = std::abs(pn - p) < 1e-15 * (pn + p);
      p = pn;
      if (done) break;
    }
    double fl, dfl, fr, dfr;
    f(p, l_, al_, fl, dfl);
    f(p, r_, ar_, fr, dfr);
    p_star_ = p;
    u_star_ = 0.5 * (l_.u + r_.u) + 0.5 * (fr - fl);
  }

  [[nodiscard]] double p_star() const { return p_star_; }
  [[nodiscard]] double u_star() const { return u_star_; }

  /// The solution at similarity coordinate s = (x - x0)/t.
  [[nodiscard]] Gas1d sample(double s) const {
    const double gm1 = g_ - 1.0, gp1 = g_ + 1.0;
    if (s <= u_star_) {      // left of the contact
      if (p_star_ > l_.p) {  // left shock
        const double sl = l_.u - al_ * std::sqrt(gp1 / (2 * g_) * p_star_ / l_.p + gm1 / (2 * g_));
        if (s <= sl) return l_;
        const double q = p_star_ / l_.p;
        return {l_.rho * (q + gm1 / gp1) / (gm1 / gp1 * q + 1.0), u_star_, p_star_};
      }
      const double head = l_.u - al_;
      const double a_star = al_ * std::pow(p_star_ / l_.p, gm1 / (2 * g_));
      const double tail = u_star_ - a_star;
      if (s <= head) return l_;
      if (s >= tail) return {l_.rho * std::pow(p_star_ / l_.p, 1.0 / g_), u_star_, p_star_};
      const double c = 2.0 / gp1 + gm1 / (gp1 * al_) * (l_.u - s);  // inside the fan (Toro 4.56)
      return {l_.rho * std::pow(c, 2.0 / gm1), 2.0 / gp1 * (al_ + gm1 / 2 * l_.u + s),
              l_.p * std::pow(c, 2 * g_ / gm1)};
    }
    if (p_star_ > r_.p) {  // right shock
      const double sr = r_.u + ar_ * std::sqrt(gp1 / (2 * g_) * p_star_ / r_.p + gm1 / (2 * g_));
      if (s >= sr) return r_;
      const double q = p_star_ / r_.p;
      return {r_.rho * (q + gm1 / gp1) / (gm1 / gp1 * q + 1.0), u_star_, p_star_};
    }
    const double head = r_.u + ar_;
    const double a_star = ar_ * std::pow(p_star_ / r_.p, gm1 / (2 * g_));
    const double tail = u_star_ + a_star;
    if (s >= head) return r_;
    if (s <= tail) return {r_.rho * std::pow(p_star_ / r_.p, 1.0 / g_), u_star_, p_star_};
    const double c = 2.0 / gp1 - gm1 / (gp1 * ar_) * (r_.u - s);
    return {r_.rho * std::pow(c, 2.0 / gm1), 2.0 / gp1 * (-ar_ + gm1 / 2 * r_.u + s), r_.p * std::pow(c, 2 * g_ / gm1)};
  }

  /// Speed of the right-going shock (valid when p_star > p_right).
  [[nodiscard]] double right_shock_speed() const {
    const double gm1 = g_ - 1.0, gp1 = g_ + 1.0;
    return r_.u + ar_ * std::sqrt(gp1 / (2 * g_) * p_star_ / r_.p + gm1 / (2 * g_));
  }
  /// Speed of the tail of a left rarefaction (valid when p_star < p_left).
  [[nodiscard]] double left_tail_speed() const {
    return u_star_ - al_ * std::pow(p_star_ / l_.p, (g_ - 1.0) / (2 * g_));
  }

 private:
  // Toro 4.6-4.7: pressure function of one side and its derivative.
  void f(double p, const Gas1d& k, double a, double& fk, double& dfk) const {
    if (p > k.p) {
      const double ak = 2.0 / ((g_ + 1.0) * k.rho), bk = (g_ - 1.0) / (g_ + 1.0) * k.p;
      const double q = std::sqrt(ak / (p + bk));
      fk = (p - k.p) * q;
      dfk = q * (1.0 - 0.5 * (p - k.p) / (bk + p));
    } else {
      fk = 2.0 * a / (g_ - 1.0) * (std::pow(p / k.p, (g_ - 1.0) / (2 * g_)) - 1.0);
      dfk = 1.0 / (k.rho * a) * std::pow(p / k.p, -(g_ + 1.0) / (2 * g_));
    }
  }

  Gas1d l_, r_;
  double g_, al_ = 0, ar_ = 0, p_star_ = 0, u_star_ = 0;
};

}  // namespace del::fluid::test
