// Benchmark (not a test): cost of the spring sweeps, the volume check and the stage velocity on a
// Kuhn box of about 60 k nodes with an inner body, and the sweeps needed per stage.
//   bench_motion [n_cells_per_side = 38] [quick: leave out the lag table]
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <random>
#include <string>

#include "box_tets.hpp"
#include "libdel/motion/interior_motion.hpp"
#include "libdel/motion/mesh_velocity.hpp"
#include "libdel/motion/spring_mesh.hpp"
#include "libdel/motion/volume_check.hpp"

using namespace del;
using namespace del::motion;
using namespace del::motion::test;

namespace {
/// CPU seconds of the calling thread: the machine is shared, wall time would count the others.
double now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Positions with the body plunged by `a` (z) and twisted by `theta` about the y axis.
void place_body(const SpringMesh& s, double a, double theta, Points3& x) {
  const auto roles = s.roles();
  const Points3& r = s.reference();
  for (Index n = 0; n < r.rows(); ++n) {
    if (roles[static_cast<std::size_t>(n)] != NodeRole::prescribed) continue;
    const double dx = r(n, 0) - 0.5, dz = r(n, 2) - 0.5;
    x(n, 0) = 0.5 + std::cos(theta) * dx + std::sin(theta) * dz;
    x(n, 1) = r(n, 1);
    x(n, 2) = 0.5 - std::sin(theta) * dx + std::cos(theta) * dz + a;
  }
}
}  // namespace

int main(int argc, char** argv) {
  const int m = argc > 1 ? std::atoi(argv[1]) : 38;
  const double h = 1.0 / m;
  auto box = make_box_tets(m, m, m, h);
  const int lo = m / 2 - m / 8, hi = m / 2 + m / 8;
  auto roles = block_roles(box, lo, hi, m / 4, m / 2, lo + m / 16, hi - m / 16, NodeRole::fixed);
  perturb(box, roles, h, 0.15, 1);
  const double t0 = now();
  SpringMesh springs(box.x, box.edges, roles, SpringOptions{});
  const double t_build = now() - t0;
  const VolumeCheck check(box.x, box.tets);
  const Index n = springs.n_nodes();
  std::printf("mesh: %d nodes (%d free), %ld edges, %ld tets; build %.3f s, spring data %.1f B/node\n", n,
              springs.n_free(), static_cast<long>(box.edges.rows()), static_cast<long>(box.tets.rows()), t_build,
              static_cast<double>(springs.bytes()) / n);

  // Sweep cost: 40 sweeps, natural (RCM-like lexicographic) order.
  Points3 x = box.x;
  place_body(springs, 0.02, 0.05, x);
  const int reps = 40;
  double t = now();
  (void)springs.move(x, reps, 0.0);
  const double per_sweep = (now() - t) / reps;
  const double entries = 2.0 * static_cast<double>(box.edges.rows()) * springs.n_free() / n;
  std::printf("sweep (natural order): %.3f ms, %.1f ns per free node, %.2f ns per neighbour entry (~%.0f per node)\n",
              1e3 * per_sweep, 1e9 * per_sweep / springs.n_free(), 1e9 * per_sweep / entries,
              entries / springs.n_free());

  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  std::mt19937 gen(3);
  std::shuffle(order.begin(), order.end(), gen);
  SpringMesh shuffled(box.x, box.edges, roles, SpringOptions{});
  shuffled.set_sweep_order(order);
  Points3 y = box.x;
  place_body(springs, 0.02, 0.05, y);
  t = now();
  (void)shuffled.move(y, reps, 0.0);
  std::printf("sweep (random order): %.3f ms\n", 1e3 * (now() - t) / reps);

  // Sweeps from the reference start to a tolerance (cold start: the worst case).
  for (const double tol : {1e-2, 1e-3, 1e-4, 1e-6}) {
    Points3 z = box.x;
    place_body(springs, 0.02, 0.05, z);
    const auto rep = springs.move(z, 0, tol);
    std::printf("cold start to tolerance %.0e: %d sweeps (%s), residual %.2e m\n", tol, rep.sweeps,
                rep.converged ? "converged" : "capped", springs.residual(z));
  }
  Points3 exact = box.x;
  place_body(springs, 0.02, 0.05, exact);
  (void)springs.move(exact, 0, 1e-12);

  // Warm start through a sinusoidal body motion, 100 steps per cycle, five stages per step, with
  // InteriorMotion (the coupled solver's path): the lag of a fixed sweep count behind the
  // converged map (largest node error at step ends after the first 10 steps, relative to the
  // body amplitude), with and without the predictor, and the cost per stage.
  const double amp = 0.02, twist = 0.05;
  const double alpha[5] = {0.25, 1.0 / 6.0, 0.375, 0.5, 1.0};
  const double amp_nodes = (exact - box.x).rowwise().norm().maxCoeff() * amp / 0.02;
  const bool quick = argc > 2 && std::string(argv[2]) == "quick";
  for (const bool predict : {true, false}) {
    if (quick) break;
    for (const int sweeps : {1, 2, 5, 10}) {
      SpringOptions opt;
      opt.sweeps = sweeps;
      InteriorMotion motion(box.x, box.edges, box.tets, roles, opt, predict);
      Points3 w = box.x, conv = box.x;
      const double dt = 1.0 / 100;
      const int steps = 60;
      double worst = 0.0, t_stage = 0.0, min_ratio = 1.0;
      for (int step = 0; step < steps; ++step) {
        motion.begin_step(step * dt, w);
        for (const double al : alpha) {
          const double ts = (step + al) * dt;
          const double s = std::sin(2.0 * std::numbers::pi * ts);
          place_body(springs, amp * s, twist * s, w);
          const double c = now();
          const auto& r = motion.move_stage(ts, w);
          t_stage += now() - c;
          min_ratio = std::min(min_ratio, r.volumes.min_ratio);
          if (step >= 10 && step % 10 == 9 && al == 1.0) {
            place_body(springs, amp * s, twist * s, conv);
            (void)springs.move(conv, 0, 1e-10);
            worst = std::max(worst, (w - conv).rowwise().norm().maxCoeff() / amp_nodes);
          }
        }
      }
      std::printf(
          "%s predictor, %2d sweeps/stage: lag <= %.2e of amplitude; %.2f ms per stage (sweeps + velocity + "
          "volume check); min volume ratio %.4f\n",
          predict ? "with   " : "without", sweeps, worst, 1e3 * t_stage / (5 * steps), min_ratio);
    }
  }
  // Tolerance mode through the same motion (the setting that keeps the free stream second order,
  // tests/motion/test_free_stream_motion.cpp): sweeps needed per stage with the predictor.
  for (const int steps_per_cycle : {100, 1000})
    for (const double tol : {1e-4, 1e-6}) {
      SpringOptions opt;
      opt.tolerance = tol;
      InteriorMotion motion(box.x, box.edges, box.tets, roles, opt, true);
      Points3 w = box.x;
      const double dt = 1.0 / steps_per_cycle;
      const int steps = 30;
      long sweeps_done = 0;
      double t_stage = 0.0;
      for (int step = 0; step < steps; ++step) {
        motion.begin_step(step * dt, w);
        for (const double al : alpha) {
          const double ts = (step + al) * dt;
          const double s = std::sin(2.0 * std::numbers::pi * ts);
          place_body(springs, amp * s, twist * s, w);
          const double c = now();
          const auto& r = motion.move_stage(ts, w);
          if (step >= 5) {
            t_stage += now() - c;
            sweeps_done += r.sweeps.sweeps;
          }
        }
      }
      std::printf("tolerance %.0e, %4d steps/cycle, predictor: %.1f sweeps per stage (steps 6-30), %.2f ms per stage\n",
                  tol, steps_per_cycle, static_cast<double>(sweeps_done) / (5.0 * (steps - 5)),
                  1e3 * t_stage / (5 * (steps - 5)));
    }
  Points3 v = exact, u(n, 3);
  MeshVelocity mv(n);
  mv.begin_step(0.0, box.x);
  mv.begin_step(0.01, box.x);
  t = now();
  for (int k = 0; k < 20; ++k) mv.stage_velocity(0.015, v, u);
  const double t_vel = (now() - t) / 20;
  t = now();
  double sink = 0;
  for (int k = 0; k < 20; ++k) sink += check.check(v).min_ratio;
  std::printf("stage velocity %.2f ms, volume check %.2f ms (%.1f ns per cell)%s\n", 1e3 * t_vel,
              1e3 * (now() - t) / 20, 1e9 * (now() - t) / 20 / static_cast<double>(box.tets.rows()),
              sink > 0 ? "" : " ");
  return 0;
}
