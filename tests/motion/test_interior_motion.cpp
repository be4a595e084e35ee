// The per-stage path the coupled solver uses (InteriorMotion): for a prescribed sinusoidal body
// motion the mesh velocity of every node matches the analytic derivative of the converged spring
// map at second order in dt; the predictor shrinks the lag of a small fixed sweep count; a saved
// and restored state continues bit for bit; a large motion yields the inversion report.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "box_tets.hpp"
#include "libdel/motion/interior_motion.hpp"

using namespace del;
using namespace del::motion;
using namespace del::motion::test;

namespace {

constexpr double alpha[5] = {1.0 / 4.0, 1.0 / 6.0, 3.0 / 8.0, 1.0 / 2.0, 1.0};
constexpr double omega = 2.0 * std::numbers::pi;

struct Case {
  BoxTets box = make_box_tets(10, 8, 8, 0.1);
  std::vector<NodeRole> roles;
  Points3 pattern;  ///< body displacement pattern D (plunge plus twist), zero elsewhere
  Case() {
    roles = block_roles(box, 4, 6, 3, 5, 3, 5, NodeRole::fixed);
    perturb(box, roles, 0.1, 0.2, 9);
    pattern = Points3::Zero(box.x.rows(), 3);
    for (Index n = 0; n < box.x.rows(); ++n)
      if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) {
        pattern(n, 2) = 0.02 + 0.05 * (box.x(n, 0) - 0.5);
        pattern(n, 0) = -0.05 * (box.x(n, 2) - 0.4);
      }
  }
  void place_body(double s, Points3& x) const {
    for (Index n = 0; n < x.rows(); ++n)
      if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) x.row(n) = box.x.row(n) + s * pattern.row(n);
  }
};

/// Runs `steps` steps over [0, 1] s, returns the largest stage-velocity error (steps >= 2) against
/// omega cos(omega t) L(D), and the largest position error at the ends of steps 11.. against
/// sin(omega t) L(D).
std::array<double, 2> run(const Case& c, int steps, const SpringOptions& opt, bool predict, const Points3& map) {
  InteriorMotion motion(c.box.x, c.box.edges, c.box.tets, c.roles, opt, predict);
  Points3 x = c.box.x;
  const double dt = 1.0 / steps;
  double eu = 0.0, ex = 0.0;
  for (int n = 0; n < steps; ++n) {
    motion.begin_step(n * dt, x);
    for (const double a : alpha) {
      const double t = (n + a) * dt;
      c.place_body(std::sin(omega * t), x);
      const auto& r = motion.move_stage(t, x);
      if (!r.volumes.ok())
        BOOST_TEST_MESSAGE("predict " << predict << " step " << n << " t " << t << " " << r.volumes.min_ratio);
      BOOST_REQUIRE(r.volumes.ok());
      if (n > 0) eu = std::max(eu, (motion.velocity() - omega * std::cos(omega * t) * map).cwiseAbs().maxCoeff());
    }
    if (n >= 10)  // past the start-up transient (the first step has no predictor)
      ex = std::max(ex, (x - c.box.x - std::sin(omega * (n + 1) * dt) * map).rowwise().norm().maxCoeff());
  }
  return {eu, ex};
}

/// L(D): the converged spring map of the pattern (displacements of every node).
Points3 spring_map(const Case& c) {
  const SpringMesh s(c.box.x, c.box.edges, c.roles, SpringOptions{});
  Points3 x = c.box.x;
  c.place_body(1.0, x);
  (void)s.move(x, 0, 1e-14);
  return x - c.box.x;
}

}  // namespace

BOOST_AUTO_TEST_CASE(stage_velocity_of_the_moved_mesh_is_second_order) {
  const Case c;
  const Points3 map = spring_map(c);
  SpringOptions opt;
  opt.tolerance = 1e-12;  // converged: positions are sin(omega t) L(D) to rounding
  const auto e40 = run(c, 40, opt, true, map), e80 = run(c, 80, opt, true, map);
  const double order = std::log2(e40[0] / e80[0]);
  BOOST_TEST_MESSAGE("velocity error 40 steps " << e40[0] << ", 80 steps " << e80[0] << " m/s: order " << order);
  BOOST_TEST(order > 1.85);  // second order (MeshVelocity), cf. motion_velocity
  BOOST_TEST(order < 2.2);
  BOOST_TEST(e80[1] < 1e-10);  // converged positions follow the linear map
}

BOOST_AUTO_TEST_CASE(predictor_reduces_the_lag_of_few_sweeps) {
  const Case c;
  const Points3 map = spring_map(c);
  SpringOptions opt;
  opt.sweeps = 2;
  const auto with = run(c, 100, opt, true, map), without = run(c, 100, opt, false, map);
  const double amp = map.rowwise().norm().maxCoeff();
  BOOST_TEST_MESSAGE("2 sweeps/stage, 100 steps/cycle: position lag / amplitude "
                     << with[1] / amp << " with predictor, " << without[1] / amp << " without");
  BOOST_TEST(with[1] < 0.5 * without[1]);
}

BOOST_AUTO_TEST_CASE(restored_state_continues_bit_for_bit) {
  const Case c;
  SpringOptions opt;
  opt.sweeps = 3;
  const double dt = 0.01;
  auto advance = [&](InteriorMotion& m, Points3& x, int from, int to) {
    for (int n = from; n < to; ++n) {
      m.begin_step(n * dt, x);
      for (const double a : alpha) {
        c.place_body(std::sin(omega * (n + a) * dt), x);
        (void)m.move_stage((n + a) * dt, x);
      }
    }
  };
  InteriorMotion a(c.box.x, c.box.edges, c.box.tets, c.roles, opt);
  Points3 xa = c.box.x;
  advance(a, xa, 0, 4);
  const InteriorMotionState saved = a.state();
  const Points3 x_saved = xa;
  advance(a, xa, 4, 7);
  InteriorMotion b(c.box.x, c.box.edges, c.box.tets, c.roles, opt);
  b.restore(saved);
  Points3 xb = x_saved;
  advance(b, xb, 4, 7);
  BOOST_TEST((xa - xb).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((a.velocity() - b.velocity()).cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_CASE(large_motion_stops_with_the_inversion_report) {
  const Case c;
  InteriorMotion m(c.box.x, c.box.edges, c.box.tets, c.roles, SpringOptions{});
  Points3 x = c.box.x;
  m.begin_step(0.0, x);
  // Body plunged by 0.4 m: its top (z = 0.5) passes the ceiling (z = 0.8).
  for (Index n = 0; n < x.rows(); ++n)
    if (c.roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) x(n, 2) += 0.4;
  const auto& r = m.move_stage(0.1, x);
  BOOST_TEST(!r.volumes.ok());
  BOOST_REQUIRE(r.volumes.inversion.has_value());
  BOOST_TEST(r.volumes.inversion->centroid(2) > 0.5);  // between the body's top and the ceiling
  BOOST_TEST_MESSAGE(r.volumes.describe());
}
