// MPI readiness without MPI: the box is split into two slabs, each "rank" (a thread) holds its
// owned nodes first and one layer of ghost nodes appended, and an in-process implementation of
// par::HaloExchange / par::Reduction copies ghost values between the two. The two-rank run must
// reproduce the serial run at every owned node bit for bit (edges in global node order), on a
// fixed and on a moving mesh. This proves every neighbour access of the solver
// goes through the exchange interface at the right moments.
#include <boost/test/unit_test.hpp>

#include <array>
#include <barrier>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

namespace {

/// Shared memory of the two in-process ranks.
struct Shared {
  std::barrier<> sync{2};
  std::array<std::vector<double>, 2> buffer;
  std::array<std::vector<double>, 2> reduce;
  std::array<std::vector<Index>, 2> keys;
};

/// One rank's view: which of its owned nodes the other rank needs (in the other rank's ghost
/// order) and where its own ghosts go.
class InProcessComm final : public par::HaloExchange, public par::Reduction {
 public:
  InProcessComm(Shared& shared, int rank, std::vector<Index> send, std::vector<Index> ghost_slots)
      : shared_(shared), rank_(rank), send_(std::move(send)), ghosts_(std::move(ghost_slots)) {}

  void begin(par::NodalField f) override {
    auto& out = shared_.buffer[static_cast<std::size_t>(rank_)];
    out.resize(send_.size() * static_cast<std::size_t>(f.n_comp));
    for (std::size_t s = 0; s < send_.size(); ++s)
      for (int c = 0; c < f.n_comp; ++c)
        out[s * f.n_comp + c] = f.data[static_cast<std::size_t>(send_[s]) * f.n_comp + c];
    shared_.sync.arrive_and_wait();
  }
  void end(par::NodalField f) override {
    const auto& in = shared_.buffer[static_cast<std::size_t>(1 - rank_)];
    for (std::size_t g = 0; g < ghosts_.size(); ++g)
      for (int c = 0; c < f.n_comp; ++c)
        f.data[static_cast<std::size_t>(ghosts_[g]) * f.n_comp + c] = in[g * f.n_comp + c];
    shared_.sync.arrive_and_wait();  // both read before either buffer is reused
  }
  [[nodiscard]] double min(double local) const override {
    return combine(local, [](double a, double b) { return std::min(a, b); });
  }
  [[nodiscard]] double max(double local) const override {
    return combine(local, [](double a, double b) { return std::max(a, b); });
  }
  void sum(std::span<double> v) const override {
    shared_.reduce[static_cast<std::size_t>(rank_)].assign(v.begin(), v.end());
    shared_.sync.arrive_and_wait();
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = shared_.reduce[0][i] + shared_.reduce[1][i];  // fixed order
    shared_.sync.arrive_and_wait();
  }
  using Reduction::sum;
  void ordered_sum(std::span<const Index> key, std::span<const double> values, std::span<double> out) const override {
    auto& mine = shared_.reduce[static_cast<std::size_t>(rank_)];
    mine.assign(values.begin(), values.end());
    shared_.keys[static_cast<std::size_t>(rank_)].assign(key.begin(), key.end());
    shared_.sync.arrive_and_wait();
    std::vector<Index> keys = shared_.keys[0];
    keys.insert(keys.end(), shared_.keys[1].begin(), shared_.keys[1].end());
    std::vector<double> all = shared_.reduce[0];
    all.insert(all.end(), shared_.reduce[1].begin(), shared_.reduce[1].end());
    std::vector<Index> order;
    par::sum_in_key_order(keys, all, out, order);
    shared_.sync.arrive_and_wait();
  }
  void gather_all(std::span<const Index>, std::span<const double>, int, std::span<double>) const override {
    throw std::logic_error("gather_all is not used by the flow solver");
  }
  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int n_ranks() const override { return 2; }

 private:
  template <class Op>
  double combine(double local, Op op) const {
    shared_.reduce[static_cast<std::size_t>(rank_)].assign(1, local);
    shared_.sync.arrive_and_wait();
    const double r = op(shared_.reduce[0][0], shared_.reduce[1][0]);
    shared_.sync.arrive_and_wait();
    return r;
  }
  Shared& shared_;
  int rank_;
  std::vector<Index> send_, ghosts_;
};

/// A rank's local mesh: owned nodes (global order), then ghost nodes (global order).
struct LocalMesh {
  std::vector<Index> global;  ///< local -> global
  Index n_owned = 0;
  Points3 x;
  Tets tet;
  BoundaryFaces faces;
};

LocalMesh extract(const test::BoxMesh& g, const std::vector<int>& owner, int rank) {
  const Index n = static_cast<Index>(g.x.rows());
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Index> tets;
  for (Eigen::Index t = 0; t < g.tet.rows(); ++t) {
    bool mine = false;
    for (int c = 0; c < 4; ++c) mine |= owner[static_cast<std::size_t>(g.tet(t, c))] == rank;
    if (!mine) continue;
    tets.push_back(t);
    for (int c = 0; c < 4; ++c) used[static_cast<std::size_t>(g.tet(t, c))] = 1;
  }
  LocalMesh m;
  for (Index i = 0; i < n; ++i)
    if (owner[static_cast<std::size_t>(i)] == rank) m.global.push_back(i);
  m.n_owned = static_cast<Index>(m.global.size());
  for (Index i = 0; i < n; ++i)
    if (used[static_cast<std::size_t>(i)] && owner[static_cast<std::size_t>(i)] != rank) m.global.push_back(i);
  std::vector<Index> local(static_cast<std::size_t>(n), -1);
  for (std::size_t l = 0; l < m.global.size(); ++l)
    local[static_cast<std::size_t>(m.global[l])] = static_cast<Index>(l);
  m.x.resize(static_cast<Eigen::Index>(m.global.size()), 3);
  for (std::size_t l = 0; l < m.global.size(); ++l) m.x.row(static_cast<Eigen::Index>(l)) = g.x.row(m.global[l]);
  m.tet.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int c = 0; c < 4; ++c)
      m.tet(static_cast<Eigen::Index>(t), c) = local[static_cast<std::size_t>(g.tet(tets[t], c))];
  std::vector<std::array<Index, 3>> tri;
  for (Eigen::Index f = 0; f < g.faces.tri.rows(); ++f) {
    bool mine = false, local_face = true;
    for (int c = 0; c < 3; ++c) {
      mine |= owner[static_cast<std::size_t>(g.faces.tri(f, c))] == rank;
      local_face &= local[static_cast<std::size_t>(g.faces.tri(f, c))] >= 0;
    }
    if (!mine || !local_face) continue;
    tri.push_back({local[static_cast<std::size_t>(g.faces.tri(f, 0))],
                   local[static_cast<std::size_t>(g.faces.tri(f, 1))],
                   local[static_cast<std::size_t>(g.faces.tri(f, 2))]});
    m.faces.tag.push_back(g.faces.tag[static_cast<std::size_t>(f)]);
  }
  m.faces.tri.resize(static_cast<Eigen::Index>(tri.size()), 3);
  for (std::size_t f = 0; f < tri.size(); ++f)
    for (int c = 0; c < 3; ++c) m.faces.tri(static_cast<Eigen::Index>(f), c) = tri[f][static_cast<std::size_t>(c)];
  m.faces.kind_of = g.faces.kind_of;
  return m;
}

State initial_state(const Points3& x) {
  State w(5, x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const Eigen::Vector3d p = x.row(i).transpose() - Eigen::Vector3d(0.45, 0.5, 0.5);
    const double bump = std::exp(-p.squaredNorm() / 0.03);
    w.col(i) = conserved(1.0 + 0.3 * bump, Eigen::Vector3d(0.5, 0.1 * bump, 0), 1.0 / 1.4 + 0.3 * bump, 1.4).array();
  }
  return w;
}

/// Smooth interior motion vanishing on the box boundary.
void move(const Points3& x_ref, double t, Points3& x, Points3& u) {
  for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
    const double psi = std::sin(std::numbers::pi * x_ref(i, 0)) * std::sin(std::numbers::pi * x_ref(i, 1)) *
                       std::sin(std::numbers::pi * x_ref(i, 2));
    for (int d = 0; d < 3; ++d) x(i, d) = x_ref(i, d);
    x(i, 2) += 0.03 * std::sin(3.0 * t) * psi;
    u(i, 0) = u(i, 1) = 0.0;
    u(i, 2) = 0.09 * std::cos(3.0 * t) * psi;
  }
}

template <class Comm>
State run(const Points3& x_ref, const Tets& tet, const BoundaryFaces& faces, Index n_owned, Comm& comm, bool moving,
          int steps, std::span<const Index> global = {}) {
  EdgeTopology topo = build_edge_topology(x_ref, tet, faces, LocalNumbering{n_owned, global, {}});
  const FreeStream fs{1.0, Eigen::Vector3d(0.5, 0, 0), 1.0 / 1.4};
  FlowSolver s(std::move(topo), fs, FlowOptions{}, comm, comm);
  State w = initial_state(x_ref);
  MeshMotion motion = [&](double t, Points3& x, Points3& u) { move(x_ref, t, x, u); };
  if (moving) {
    Points3 x(x_ref.rows(), 3), u(x_ref.rows(), 3);
    move(x_ref, 0.0, x, u);
    s.set_mesh(x, u);
  } else {
    s.set_mesh(x_ref);
  }
  double t = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double dt = s.stable_time_step(w);
    if (moving)
      s.step(w, t, dt, motion);
    else
      s.step(w, dt);
    t += dt;
  }
  return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_slab_ranks_reproduce_the_serial_run) {
  auto g = test::make_box(12, 5, 5, {0, 0, 0}, {1, 1, 1});
  test::perturb_interior(g, 0.15, 21);
  g.faces.kind_of = {{test::x_min, BoundaryKind::far_field},   {test::x_max, BoundaryKind::far_field},
                     {test::y_min, BoundaryKind::slip_wall},   {test::y_max, BoundaryKind::slip_wall},
                     {test::z_min, BoundaryKind::moving_wall}, {test::z_max, BoundaryKind::far_field}};
  const Index n = static_cast<Index>(g.x.rows());
  std::vector<int> owner(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) owner[static_cast<std::size_t>(i)] = (i % (g.nx + 1)) < 6 ? 0 : 1;  // slabs in x
  const std::array<LocalMesh, 2> part = {extract(g, owner, 0), extract(g, owner, 1)};

  // Exchange lists: rank r's ghosts in its order; the other rank sends those nodes in that order.
  std::array<std::vector<Index>, 2> ghost_slots, send;
  for (int r = 0; r < 2; ++r) {
    const auto& me = part[static_cast<std::size_t>(r)];
    const auto& other = part[static_cast<std::size_t>(1 - r)];
    for (std::size_t l = static_cast<std::size_t>(me.n_owned); l < me.global.size(); ++l) {
      ghost_slots[static_cast<std::size_t>(r)].push_back(static_cast<Index>(l));
      const auto it = std::find(other.global.begin(), other.global.begin() + other.n_owned, me.global[l]);
      BOOST_REQUIRE(it != other.global.begin() + other.n_owned);
      send[static_cast<std::size_t>(1 - r)].push_back(static_cast<Index>(it - other.global.begin()));
    }
  }
  BOOST_TEST_MESSAGE("ranks: " << part[0].n_owned << " + " << part[1].n_owned << " owned, "
                               << part[0].global.size() - part[0].n_owned << " + "
                               << part[1].global.size() - part[1].n_owned << " ghosts");

  for (bool moving : {false, true}) {
    par::SingleRank serial;
    const State ref = run(g.x, g.tet, g.faces, n, serial, moving, 15);
    Shared shared;
    std::array<State, 2> out;
    std::array<std::string, 2> failure;
    auto work = [&](int r) {
      try {
        const auto& m = part[static_cast<std::size_t>(r)];
        InProcessComm comm(shared, r, send[static_cast<std::size_t>(r)], ghost_slots[static_cast<std::size_t>(r)]);
        out[static_cast<std::size_t>(r)] = run(m.x, m.tet, m.faces, m.n_owned, comm, moving, 15, m.global);
      } catch (const std::exception& e) {
        failure[static_cast<std::size_t>(r)] = e.what();
      }
    };
    std::thread t1(work, 1);
    work(0);
    t1.join();
    BOOST_REQUIRE(failure[0].empty() && failure[1].empty());
    double worst = 0.0, scale = ref.abs().maxCoeff();
    for (int r = 0; r < 2; ++r) {
      const auto& m = part[static_cast<std::size_t>(r)];
      for (Index l = 0; l < m.n_owned; ++l)
        for (int c = 0; c < 5; ++c)
          worst = std::max(
              worst, std::abs(out[static_cast<std::size_t>(r)](c, l) - ref(c, m.global[static_cast<std::size_t>(l)])));
    }
    BOOST_TEST_MESSAGE((moving ? "moving" : "fixed") << " mesh: two ranks vs serial after 15 steps, max difference "
                                                     << worst << " (state scale " << scale << ")");
    // Bit for bit: the rank's edges come in the serial order and orientation (global node
    // numbers), so every owned node adds the same terms in the same order.
    BOOST_TEST(worst == 0.0);
  }
}
