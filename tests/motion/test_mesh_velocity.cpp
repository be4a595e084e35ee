// Mesh velocity of the Runge-Kutta stages for a prescribed sinusoidal motion against the
// analytic derivative: the stage velocity (derivative of the quadratic through t_{n-1}, t_n and
// the stage) converges at second order, the one-sided difference at first order; polynomial
// motions of degree 2 and 1 are reproduced exactly by them respectively.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <numbers>

#include "libdel/motion/mesh_velocity.hpp"

using namespace del;
using namespace del::motion;

namespace {

// Stage times of the five-stage scheme (docs/method.md section 2): t_n + alpha_k dt.
constexpr std::array<double, 5> alpha = {1.0 / 4.0, 1.0 / 6.0, 3.0 / 8.0, 1.0 / 2.0, 1.0};
constexpr double omega = 2.0 * std::numbers::pi;  // one cycle per second

struct Sine {
  Points3 x0, amp;
  explicit Sine(Index n) : x0(n, 3), amp(n, 3) {
    for (Index i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        x0(i, d) = 1.0 + 0.3 * i + 0.1 * d;
        amp(i, d) = 0.01 * (1.0 + 0.5 * std::sin(1.3 * i + d));  // metres, node-dependent
      }
  }
  void position(double t, Points3& x) const { x = x0 + std::sin(omega * t) * amp; }
  void velocity(double t, Points3& u) const { u = omega * std::cos(omega * t) * amp; }
};

/// Largest stage-velocity error over the stages of the steps in [0, 1] s with step dt (the
/// first step left out: it has no t_{n-1}).
std::array<double, 2> stage_errors(double dt) {
  const Sine m(6);
  MeshVelocity mv(6);
  Points3 x(6, 3), u(6, 3), ud(6, 3), exact(6, 3), x_start(6, 3);
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  double err2 = 0.0, err1 = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    m.position(t, x_start);
    mv.begin_step(t, x_start);
    for (const double a : alpha) {
      const double ts = t + a * dt;
      m.position(ts, x);
      m.velocity(ts, exact);
      mv.stage_velocity(ts, x, u);
      MeshVelocity::difference_velocity(t, x_start, ts, x, ud);
      if (n == 0) {
        BOOST_TEST(mv.order() == 1);
        continue;
      }
      err2 = std::max(err2, (u - exact).cwiseAbs().maxCoeff());
      err1 = std::max(err1, (ud - exact).cwiseAbs().maxCoeff());
    }
  }
  BOOST_TEST(mv.order() == 2);
  return {err1, err2};
}

}  // namespace

BOOST_AUTO_TEST_CASE(stage_velocity_is_second_order_and_the_difference_first) {
  double prev1 = 0, prev2 = 0;
  for (const int steps : {20, 40, 80, 160}) {
    const auto [e1, e2] = stage_errors(1.0 / steps);
    BOOST_TEST_MESSAGE("dt = 1/" << steps << ": difference " << e1 << " m/s, quadratic " << e2 << " m/s");
    if (prev1 > 0) {
      const double p1 = std::log2(prev1 / e1), p2 = std::log2(prev2 / e2);
      BOOST_TEST_MESSAGE("  observed orders " << p1 << ", " << p2);
      // Asymptotic orders 1 and 2; the bands allow the pre-asymptotic drift at 20-40 steps.
      BOOST_TEST(p1 > 0.9);
      BOOST_TEST(p1 < 1.15);
      BOOST_TEST(p2 > 1.85);
      BOOST_TEST(p2 < 2.2);
    }
    prev1 = e1;
    prev2 = e2;
  }
  // Size of the error: interpolation theory bounds the derivative error at the stage by
  // |x'''|/6 (t_k - t_{n-1})(t_k - t_n) <= omega^3 amp / 6 * (2 dt)(dt) (last stage, alpha = 1),
  // amp <= 0.015 m (|x'''| <= omega^3 amp); 2 % slack for rounding only.
  const double dt = 1.0 / 80;
  const double bound = std::pow(omega, 3) * 0.015 / 3.0 * dt * dt;
  const double e = stage_errors(dt).at(1);
  BOOST_TEST_MESSAGE("dt = 1/80: error " << e << " m/s, bound " << bound << " m/s");
  BOOST_TEST(e < 1.02 * bound);
  BOOST_TEST(e > 0.5 * bound);  // and the bound is attained: the formula describes the error
}

BOOST_AUTO_TEST_CASE(polynomial_motions_are_exact) {
  // x = a + b t + c t^2: the quadratic's derivative is exact; x = a + b t: the difference is too.
  Points3 a(2, 3), b(2, 3), c(2, 3);
  a << 1, 2, 3, 4, 5, 6;
  b << 0.1, -0.2, 0.3, 0.05, 0.0, -0.4;
  c << 0.7, 0.1, -0.3, 0.2, 0.9, -0.6;
  MeshVelocity mv(2);
  Points3 x(2, 3), u(2, 3), ud(2, 3), x0(2, 3);
  const double dt = 0.013;
  for (int n = 0; n < 4; ++n) {
    const double t = 0.2 + n * dt;
    x0 = a + t * b + t * t * c;
    mv.begin_step(t, x0);
    for (const double al : alpha) {
      const double ts = t + al * dt;
      x = a + ts * b + ts * ts * c;
      mv.stage_velocity(ts, x, u);
      if (n > 0) BOOST_TEST((u - (b + 2.0 * ts * c)).cwiseAbs().maxCoeff() < 1e-11);
      const Points3 lin = a + ts * b;
      MeshVelocity::difference_velocity(t, Points3(a + t * b), ts, lin, ud);
      BOOST_TEST((ud - b).cwiseAbs().maxCoeff() < 1e-11);
    }
  }
}
