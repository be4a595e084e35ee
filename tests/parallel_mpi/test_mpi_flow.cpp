// Serial = parallel for the flow solver under mpiexec (2 or 3 ranks), bit for bit: a perturbed box
// (far field at x = 0 and x = 1, slip walls on the other four sides) with a smooth
// density/pressure/velocity bump is run 20 steps serially (every rank runs the whole mesh with
// par::SingleRank) on a fixed and on a moving mesh, and partitioned (slabs in y, MpiHalo +
// MpiReduction on the rank's local mesh, edges built from its global numbering). Every owned
// node, every time step and the residual norm must equal the serial run's bits; a run whose halo
// never exchanges must differ (so the comparison can fail). Set-ups: 1 ghost layer with the cells
// touching owned nodes (the fluid contract), 2 and 4 layers keeping every local cell or only
// those touching owned nodes (extra ghosts must not change the owned answer).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <numeric>

#include "box.hpp"
#include "libdel/core/error.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/local_mesh.hpp"
#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_halo.hpp"
#include "libdel/parallel/mpi_reduction.hpp"
#include "libdel/parallel/partition.hpp"
#include "tests/support/mpi_test.hpp"

using namespace del;
using namespace del::fluid;

namespace {

constexpr int steps = 20;
constexpr double gamma_air = 1.4;

const FreeStream free_stream{1.0, Eigen::Vector3d(0.5, 0.0, 0.0), 1.0 / gamma_air};

/// Smooth bump in density, pressure and cross-flow velocity centred in the box.
State initial_state(const Points3& x) {
  State w(5, x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const Eigen::Vector3d d = x.row(i).transpose() - Eigen::Vector3d(0.45, 1.0, 0.35);
    const double bump = std::exp(-d.squaredNorm() / 0.05);
    w.col(i) = conserved(1.0 + 0.3 * bump, Eigen::Vector3d(0.5, 0.1 * bump, -0.05 * bump), 1.0 / gamma_air + 0.3 * bump,
                         gamma_air)
                   .array();
  }
  return w;
}

BoundaryFaces faces_of(const Tris& tri, const std::vector<int>& tag) {
  BoundaryFaces f;
  f.tri = tri;
  f.tag = tag;
  f.kind_of = {{test::x_min, BoundaryKind::far_field}, {test::x_max, BoundaryKind::far_field},
               {test::y_min, BoundaryKind::slip_wall}, {test::y_max, BoundaryKind::slip_wall},
               {test::z_min, BoundaryKind::slip_wall}, {test::z_max, BoundaryKind::slip_wall}};
  return f;
}

/// A HaloExchange that times another (wall clock inside begin and end).
class TimedHalo final : public par::HaloExchange {
 public:
  explicit TimedHalo(par::HaloExchange& inner) : inner_(inner) {}
  void begin(par::NodalField f) override {
    timed([&] { inner_.begin(f); });
  }
  void end(par::NodalField f) override {
    timed([&] { inner_.end(f); });
    ++calls;
  }
  double seconds = 0;
  long calls = 0;

 private:
  template <class F>
  void timed(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  par::HaloExchange& inner_;
};

/// Smooth interior motion in z vanishing on the box [0,1] x [0,2] x [0,0.7] boundary (walls stay put).
void move(const Points3& x_ref, double t, Points3& x, Points3& u) {
  for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
    const double psi = std::sin(std::numbers::pi * x_ref(i, 0)) * std::sin(std::numbers::pi * x_ref(i, 1) / 2.0) *
                       std::sin(std::numbers::pi * x_ref(i, 2) / 0.7);
    x.row(i) = x_ref.row(i);
    x(i, 2) += 0.02 * std::sin(3.0 * t) * psi;
    u(i, 0) = u(i, 1) = 0.0;
    u(i, 2) = 0.06 * std::cos(3.0 * t) * psi;
  }
}

struct Run {
  State w;
  std::vector<double> dt;
  double rms = 0;  ///< residual_rms of the last step
  double seconds = 0;
};

/// `steps` steps from the initial state on a fixed or moving mesh; dt from the solver, or
/// `fixed_dt[n]` when given.
Run run(const Points3& x, const Tets& tets, const BoundaryFaces& faces, const LocalNumbering& numbering,
        par::HaloExchange& halo, par::Reduction& reduce, bool moving, const std::vector<double>* fixed_dt = nullptr) {
  EdgeTopology topo = build_edge_topology(x, tets, faces, numbering);
  FlowSolver s(std::move(topo), free_stream, FlowOptions{}, halo, reduce);
  Points3 xm(x.rows(), 3), um(x.rows(), 3);
  const MeshMotion motion = [&](double t, Points3& xo, Points3& uo) { move(x, t, xo, uo); };
  if (moving) {
    move(x, 0.0, xm, um);
    s.set_mesh(xm, um);
  } else {
    s.set_mesh(x);
  }
  Run out{initial_state(x), {}, 0, 0};
  double t = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < steps; ++n) {
    out.dt.push_back(fixed_dt ? (*fixed_dt)[static_cast<std::size_t>(n)] : s.stable_time_step(out.w));
    if (moving)
      s.step(out.w, t, out.dt.back(), motion);
    else
      s.step(out.w, out.dt.back());
    t += out.dt.back();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.rms = s.residual_rms();
  return out;
}

}  // namespace

void del::test::run_mpi_test(const del::test::MpiTest& t) {
  par::MpiComm& comm = t.comm;
  par::MpiReduction& reduce = t.reduce;
  test::MpiCheck& check = t.check;
  const int me = comm.rank();

  const test::Box box = test::make_box(8, 15, 5, 1.0, 2.0, 0.7, 0.15);
  const BoundaryFaces global_faces = faces_of(box.face, box.tag);
  for (bool moving : {false, true}) {
    const std::string mesh_kind = moving ? "moving mesh" : "fixed mesh";
    par::SingleRank serial_comm;
    const Run serial = run(box.x, box.tet, global_faces, {}, serial_comm, serial_comm, moving);
    const double scale = serial.w.abs().maxCoeff();
    // The bump must have moved: the serial state after 20 steps differs from the initial one.
    check((serial.w - initial_state(box.x)).abs().maxCoeff() > 1e-3, mesh_kind + ": the flow evolves over 20 steps");
    {
      std::ostringstream os;
      os << "mesh: " << box.x.rows() << " nodes, " << box.tet.rows() << " tets, " << box.face.rows()
         << " boundary faces; " << mesh_kind << ", serial 20 steps " << serial.seconds << " s";
      check.note(os.str());
    }

    struct Setup {
      int layers;
      par::LocalCells cells;
      const char* name;
      bool solver_told = false;  ///< the solver knows the layers (computes on them, exchanges less)
    };
    for (const Setup& setup : {Setup{1, par::LocalCells::touching_owned, "1 ghost layer, cells touching owned nodes"},
                               Setup{2, par::LocalCells::all_local, "2 ghost layers, all local cells"},
                               Setup{4, par::LocalCells::touching_owned, "4 ghost layers, cells touching owned nodes"},
                               Setup{4, par::LocalCells::all_local, "4 ghost layers, all local cells"},
                               Setup{4, par::LocalCells::all_local, "4 ghost layers, fewer exchanges", true},
                               Setup{2, par::LocalCells::all_local, "2 ghost layers, fewer exchanges", true}}) {
      const par::Partition p = par::partition_slabs(box.x, box.tet, comm.size(), setup.layers);
      const par::RankPart& part = p.ranks[static_cast<std::size_t>(me)];
      const par::LocalMesh m = par::build_local_mesh(box.x, box.tet, box.face, box.tag, part, setup.cells);
      check(reduce.sum(static_cast<double>(m.n_owned)) == static_cast<double>(box.x.rows()),
            "owned nodes cover the mesh");
      const BoundaryFaces local_faces = faces_of(m.faces, m.face_tag);
      par::MpiHalo mpi_halo(comm, part, 5);
      TimedHalo halo(mpi_halo);
      const LocalNumbering numbering{m.n_owned, m.local_to_global, m.face_global, setup.solver_told ? setup.layers : 1};
      const Run par_run = run(m.x, m.tets, local_faces, numbering, halo, reduce, moving);

      double worst = 0.0;
      Index identical = 0;
      for (Index l = 0; l < m.n_owned; ++l) {
        const Index g = m.local_to_global[static_cast<std::size_t>(l)];
        bool same = true;
        for (int c = 0; c < 5; ++c) {
          worst = std::max(worst, std::abs(par_run.w(c, l) - serial.w(c, g)));
          same = same && std::memcmp(&par_run.w(c, l), &serial.w(c, g), sizeof(double)) == 0;
        }
        identical += same ? 1 : 0;
      }
      double dt_diff = 0.0;
      for (int n = 0; n < steps; ++n)
        dt_diff = std::max(dt_diff,
                           std::abs(par_run.dt[static_cast<std::size_t>(n)] - serial.dt[static_cast<std::size_t>(n)]) /
                               serial.dt[static_cast<std::size_t>(n)]);
      const double worst_all = reduce.max(worst), dt_all = reduce.max(dt_diff);
      const double identical_all = reduce.sum(static_cast<double>(identical));
      const double par_seconds = reduce.max(par_run.seconds), halo_seconds = reduce.max(halo.seconds);
      const double rms_diff = std::abs(par_run.rms - serial.rms) / serial.rms;
      std::ostringstream os;
      os << mesh_kind << ", " << setup.name << ", " << comm.size() << " ranks: max |W - W_serial| over owned nodes "
         << worst_all << " (state scale " << scale << "), max relative dt difference " << dt_all
         << ", bit-identical owned nodes " << identical_all << " of " << box.x.rows()
         << ", residual rms relative difference " << rms_diff << ", slowest rank 20 steps " << par_seconds
         << " s of which " << halo_seconds << " s in " << halo.calls << " exchanges";
      check.note(os.str());
      // Bit for bit: edges ordered and oriented by global node number, so each owned node sums
      // the serial terms in the serial order; the residual norm summed in global node order.
      check(worst_all == 0.0 && identical_all == static_cast<double>(box.x.rows()),
            mesh_kind + ", " + setup.name + ": owned states equal the serial run's bit for bit");
      check(dt_all == 0.0, mesh_kind + ", " + setup.name + ": time steps equal the serial run's");
      check(reduce.min(par_run.rms) == reduce.max(par_run.rms),
            mesh_kind + ", " + setup.name + ": residual norm identical on all ranks");
      check(par_run.rms == serial.rms, mesh_kind + ", " + setup.name + ": residual norm equals the serial one");
      // Four layers absorb a stage's reach after the state's exchange (dissipation 2 with the
      // Laplacian refreshed, 3 Jacobi sweeps): per step the state before each of the 5 stages and
      // the time step (and the step's start on a moving mesh), the Laplacian and the sensor in
      // stages 1-2, no sweep exchange; one layer needs 25 per step.
      if (setup.solver_told && setup.layers == 4)
        check(halo.calls == (moving ? 11 : 10) * steps, mesh_kind + ", 4 layers: 10 exchanges per step (11 moving)");

      // Negative control: the same local mesh with ghosts never refreshed must differ visibly.
      // It runs with the serial time steps and no collective call, so a rank whose stale
      // ghosts drive the state non-physical (del::Error) cannot leave the others waiting.
      if (setup.layers == 1 && !moving) {
        par::SingleRank no_exchange;
        double off = 0.0;
        try {
          const Run stale = run(m.x, m.tets, local_faces, numbering, no_exchange, no_exchange, false, &serial.dt);
          for (Index l = 0; l < m.n_owned; ++l)
            for (int c = 0; c < 5; ++c)
              off =
                  std::max(off, std::abs(stale.w(c, l) - serial.w(c, m.local_to_global[static_cast<std::size_t>(l)])));
        } catch (const Error&) {
          off = std::numeric_limits<double>::infinity();  // broke down: certainly not the serial answer
        }
        const double off_all = reduce.max(off);
        std::ostringstream os2;
        os2 << "control without exchanges: max difference " << off_all;
        check.note(os2.str());
        check(off_all > 1e-6 * scale, "a run without halo exchanges differs from the serial run");
      }
    }
  }
}
