// bench_fluid: cost of the flow solver per node and Runge-Kutta stage, split by part, and its
// memory per node, on box meshes (6 tets per cube, interior perturbed) of ~8 k and ~60 k nodes,
// or on tunnel meshes (mesh.h5 from advfront, docs/wings.md boundary kinds, Mach 0.93), on a fixed
// mesh and on a moving mesh (geometry, mass and wall normals recomputed every stage).
// Prints figures only; nothing is asserted (speed is measured, not tested).
// Usage: bench_fluid [steps] [mesh.h5 ...]   (default 20 steps per case; no mesh: the boxes)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"
#include "libdel/solver/flow/conditions.hpp"
#include "libdel/solver/flow/flow_mesh.hpp"

using namespace del;
using namespace del::fluid;

namespace {

struct Case {
  std::string name;
  Points3 x;
  Tets tet;
  BoundaryFaces faces;
  FreeStream fs;
  double motion_scale = 1.0;  ///< m of node motion amplitude per unit of 0.02 sin(pi x)...
};

Case box_case(int cubes) {
  auto mesh = test::make_box(cubes, cubes, cubes, {0, 0, 0}, {1, 1, 1});
  test::perturb_interior(mesh, 0.15, 1);
  mesh.faces.kind_of = {{test::x_min, BoundaryKind::far_field}, {test::x_max, BoundaryKind::far_field},
                        {test::y_min, BoundaryKind::slip_wall}, {test::y_max, BoundaryKind::slip_wall},
                        {test::z_min, BoundaryKind::slip_wall}, {test::z_max, BoundaryKind::far_field}};
  return {"box", mesh.x, mesh.tet, mesh.faces, FreeStream{1.0, Eigen::Vector3d(0.8, 0, 0), 1.0 / 1.4}};
}

/// A tunnel mesh.h5 with the docs/wings.md boundary kinds, air at Mach 0.93 (unit density and a).
Case file_case(const std::string& path) {
  flowrun::FlowRunOptions o;
  o.mesh = path;
  o.mach = 0.93;
  o.density = 1.0;
  o.speed_of_sound = 1.0;
  o.max_steps = 1;  // only to pass the run checks: the benchmark marches by itself
  const auto c = flowrun::resolve_conditions(o);
  const io::InputFile f(path, del::io::schema::mesh);
  auto m = flowrun::read_flow_mesh(f, c);
  // 0.2 mm peak motion: the flat cells at the wing (advfront README) must not tangle.
  return {path, std::move(m.x), std::move(m.tets), std::move(m.faces), c.free_stream(), 0.01};
}

void run(const Case& cs, bool moving, int steps) {
  const FreeStream fs = cs.fs;
  par::SingleRank comm;
  FlowSolver solver(build_edge_topology(cs.x, cs.tet, cs.faces), fs, FlowOptions{}, comm, comm);
  const Points3 x_ref = cs.x;
  // Smooth motion vanishing on the bounding box (tunnel walls stay put), moving the wing too.
  const Eigen::RowVector3d lo = x_ref.colwise().minCoeff(), ext = x_ref.colwise().maxCoeff() - lo;
  Eigen::VectorXd psi(x_ref.rows());
  for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
    psi(i) = cs.motion_scale;
    for (int d = 0; d < 3; ++d) psi(i) *= std::sin(std::numbers::pi * (x_ref(i, d) - lo(d)) / ext(d));
  }
  MeshMotion motion = [&](double t, Points3& x, Points3& u) {
    const double s = 0.02 * std::sin(2 * std::numbers::pi * t),
                 c = 0.02 * 2 * std::numbers::pi * std::cos(2 * std::numbers::pi * t);
    for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
      x(i, 0) = x_ref(i, 0);
      x(i, 1) = x_ref(i, 1);
      x(i, 2) = x_ref(i, 2) + s * psi(i);
      u(i, 0) = 0.0;
      u(i, 1) = 0.0;
      u(i, 2) = c * psi(i);
    }
  };
  if (moving) {
    Points3 x(x_ref.rows(), 3), u(x_ref.rows(), 3);
    motion(0.0, x, u);
    solver.set_mesh(x, u);
  } else {
    solver.set_mesh(x_ref);
  }
  // A pressure pulse so that the sensor and all fluxes do real work.
  State w(5, x_ref.rows());
  for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
    const Eigen::Vector3d p = ((x_ref.row(i) - lo).array() / ext.array() - 0.5).matrix().transpose();
    const double bump = std::exp(-p.squaredNorm() / 0.02);
    w.col(i) = conserved(1.0 + 0.3 * bump, fs.u, fs.p * (1.0 + 0.5 * bump), 1.4).array();
  }
  double t = 0.0;
  auto wall_start = std::chrono::steady_clock::now();
  for (int n = -1; n < steps; ++n) {  // step -1 warms caches and allocates the workspace
    if (n == 0) {
      solver.timings = {};
      wall_start = std::chrono::steady_clock::now();
    }
    const double dt = solver.stable_time_step(w);
    if (moving)
      solver.step(w, t, dt, motion);
    else
      solver.step(w, dt);
    t += dt;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const auto& tm = solver.timings;
  const double n = static_cast<double>(x_ref.rows());
  const double per = 1e6 / (n * static_cast<double>(tm.stages));
  const double bytes = static_cast<double>(solver.bytes() + static_cast<std::size_t>(w.size()) * sizeof(double)) / n;
  std::printf("%s\n", cs.name.c_str());
  std::printf(
      "%-7s %7.0f nodes %8ld edges  %6.3f us/node/stage (wall %5.3f)  [flux %.3f  diss %.3f  mass %.3f  bc %.3f  prim "
      "%.3f  dt %.3f  geom %.3f]  %5.0f B/node\n",
      moving ? "moving" : "fixed", n, static_cast<long>(solver.topology().n_edges()), tm.total() * per, wall * per,
      tm.flux * per, tm.dissipation * per, tm.mass * per, tm.boundary * per, tm.primitives * per, tm.time_step * per,
      tm.geometry * per, bytes);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  FlowOptions defaults;
  std::printf(
      "bench_fluid: %d steps x 5 stages per case, one core; consistent mass with %d Jacobi sweeps, "
      "dissipation in stages 1-2, k2 %.3g k4 %.3g; times are thread CPU time per node and stage "
      "(averaged over full steps), wall clock in brackets (inflated when the machine is shared)\n",
      steps, defaults.mass_sweeps, defaults.k2, defaults.k4);
  if (argc > 2) {
    for (int a = 2; a < argc; ++a) {
      const Case c = file_case(argv[a]);
      for (bool moving : {false, true}) run(c, moving, steps);
    }
    return 0;
  }
  for (int cubes : {19, 38}) {
    const Case c = box_case(cubes);
    for (bool moving : {false, true}) run(c, moving, steps);
  }
  return 0;
}
