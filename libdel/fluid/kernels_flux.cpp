// Galerkin flux residual in edge form, boundary closure and primitive variables.
#include <cmath>

#include "libdel/core/error.hpp"
#include "libdel/fluid/kernels.hpp"

namespace del::fluid {

Index compute_primitives(const State& w, double gamma, std::vector<double>& prim) {
  const Index n = static_cast<Index>(w.cols());
  prim.resize(static_cast<std::size_t>(n) * n_prim);
  const double* wp = w.data();
  double* pp = prim.data();
  bool bad = false;
  for (Index i = 0; i < n; ++i) {
    const double* wi = wp + 5 * i;
    double* v = pp + n_prim * i;
    const double inv_rho = 1.0 / wi[0];
    v[0] = wi[1] * inv_rho;
    v[1] = wi[2] * inv_rho;
    v[2] = wi[3] * inv_rho;
    v[3] = (gamma - 1.0) * (wi[4] - 0.5 * (wi[1] * v[0] + wi[2] * v[1] + wi[3] * v[2]));
    const double c2 = gamma * v[3] * inv_rho;
    bad |= !(wi[0] > 0.0 && c2 > 0.0 && c2 < 1e300);
    v[4] = std::sqrt(std::fabs(c2));
  }
  if (!bad) return -1;
  for (Index i = 0; i < n; ++i)
    if (!(wp[5 * i] > 0.0 && pp[n_prim * i + 3] > 0.0 && std::isfinite(pp[n_prim * i + 4]))) return i;
  return -1;
}

namespace {

/// mode 0: fixed mesh; 1: nodal mesh velocity `up` (n x 3); 2: per-edge mesh fluxes `up` (2 per
/// edge, U . eta at the edge's first and second node: MeshFlux).
template <int mode>
void edge_flux_impl(const EdgeTopology& topo, const EdgeGeometry& geom, const double* wp, const double* pp,
                    const double* up, double* qp) {
  const Index n_e = topo.n_edges();
  const Index* ep = topo.edge.data();
  const double* eta = geom.eta.data();
  for (Index e = 0; e < n_e; ++e) {
    const Index i = ep[2 * e], k = ep[2 * e + 1];
    const double ex = eta[3 * e], ey = eta[3 * e + 1], ez = eta[3 * e + 2];
    const double* wi = wp + 5 * i;
    const double* wk = wp + 5 * k;
    const double* vi = pp + n_prim * i;
    const double* vk = pp + n_prim * k;
    const double un_i = vi[0] * ex + vi[1] * ey + vi[2] * ez;
    const double un_k = vk[0] * ex + vk[1] * ey + vk[2] * ez;
    double rel_i = un_i, rel_k = un_k;  // (u - U) . eta
    if constexpr (mode == 1) {
      rel_i -= up[3 * i] * ex + up[3 * i + 1] * ey + up[3 * i + 2] * ez;
      rel_k -= up[3 * k] * ex + up[3 * k + 1] * ey + up[3 * k + 2] * ez;
    } else if constexpr (mode == 2) {
      rel_i -= up[2 * e];
      rel_k -= up[2 * e + 1];
    }
    const double ps = vi[3] + vk[3];
    double f[5];
    f[0] = 0.5 * (wi[0] * rel_i + wk[0] * rel_k);
    f[1] = 0.5 * (wi[1] * rel_i + wk[1] * rel_k + ps * ex);
    f[2] = 0.5 * (wi[2] * rel_i + wk[2] * rel_k + ps * ey);
    f[3] = 0.5 * (wi[3] * rel_i + wk[3] * rel_k + ps * ez);
    f[4] = 0.5 * (wi[4] * rel_i + wk[4] * rel_k + vi[3] * un_i + vk[3] * un_k);
    double* qi = qp + 5 * i;
    double* qk = qp + 5 * k;
    for (int c = 0; c < 5; ++c) {
      qi[c] += f[c];
      qk[c] -= f[c];
    }
  }
}

/// Mass and momentum parts of the boundary flux G = F . S of a state (rho, u, p) through area
/// vector S, relative to the mesh velocity (us_mesh = U . S); the caller adds the energy part.
inline void state_flux(double rho, const double* u, double p, const double* s, double us_mesh, double* g) {
  const double us = u[0] * s[0] + u[1] * s[1] + u[2] * s[2];
  const double rel = us - us_mesh;
  g[0] = rho * rel;
  g[1] = rho * u[0] * rel + p * s[0];
  g[2] = rho * u[1] * rel + p * s[1];
  g[3] = rho * u[2] * rel + p * s[2];
}

}  // namespace

/// The boundary closure with the mesh's normal velocity U . S of every face corner from nodal
/// velocities (`mesh_velocity`) or from precomputed mesh fluxes (`mesh_flux`), or zero.
static void boundary_flux_impl(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w,
                               const std::vector<double>& prim, const double* mesh_velocity, const MeshFlux* mesh_flux,
                               const Primitive& free_stream, double gamma,
                               std::vector<std::vector<Primitive>>& far_state, State& q);

void edge_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
               const double* mesh_velocity, State& q) {
  q.setZero(n_vars, w.cols());
  if (mesh_velocity)
    edge_flux_impl<1>(topo, geom, w.data(), prim.data(), mesh_velocity, q.data());
  else
    edge_flux_impl<0>(topo, geom, w.data(), prim.data(), nullptr, q.data());
}

void edge_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
               const MeshFlux& mesh_flux, State& q) {
  DEL_CHECK(mesh_flux.edge.size() == 2 * static_cast<std::size_t>(topo.n_edges()),
            "internal error: mesh flux of " << mesh_flux.edge.size() / 2 << " edges for " << topo.n_edges());
  q.setZero(n_vars, w.cols());
  edge_flux_impl<2>(topo, geom, w.data(), prim.data(), mesh_flux.edge.data(), q.data());
}

void boundary_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
                   const double* mesh_velocity, const Primitive& free_stream, double gamma,
                   std::vector<std::vector<Primitive>>& far_state, State& q) {
  boundary_flux_impl(topo, geom, w, prim, mesh_velocity, nullptr, free_stream, gamma, far_state, q);
}

void boundary_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
                   const MeshFlux& mesh_flux, const Primitive& free_stream, double gamma,
                   std::vector<std::vector<Primitive>>& far_state, State& q) {
  DEL_CHECK(mesh_flux.face.size() == topo.group.size(),
            "internal error: mesh flux of " << mesh_flux.face.size() << " boundary groups for " << topo.group.size());
  boundary_flux_impl(topo, geom, w, prim, nullptr, &mesh_flux, free_stream, gamma, far_state, q);
}

static void boundary_flux_impl(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w,
                               const std::vector<double>& prim, const double* mesh_velocity, const MeshFlux* mesh_flux,
                               const Primitive& free_stream, double gamma,
                               std::vector<std::vector<Primitive>>& far_state, State& q) {
  far_state.resize(topo.group.size());
  const double* wp = w.data();
  const double* pp = prim.data();
  double* qp = q.data();
  for (std::size_t gi = 0; gi < topo.group.size(); ++gi) {
    const BoundaryGroup& g = topo.group[gi];
    const BoundaryGeometry& bg = geom.group[gi];
    const bool wall = g.kind == BoundaryKind::slip_wall || g.kind == BoundaryKind::moving_wall;
    auto& fs = far_state[gi];
    if (!wall) {  // boundary states of the group's nodes
      fs.resize(g.node.size());
      for (std::size_t a = 0; a < g.node.size(); ++a) {
        const double* v = pp + n_prim * g.node[a];
        const Primitive in{{v[0], v[1], v[2]}, v[3], wp[5 * g.node[a]]};
        fs[a] = g.kind == BoundaryKind::far_field
                    ? far_field_state(in, free_stream, &bg.node_normal(static_cast<Eigen::Index>(a), 0), gamma)
                    : in;
      }
    }
    for (Eigen::Index f = 0; f < g.face.rows(); ++f) {
      const double* s = &bg.area_normal(f, 0);
      double gf[3][5];  // boundary flux G . S at the face's nodes
      double ff[3][5];  // interior flux F . S at the face's nodes (not needed where G = F)
      for (int j = 0; j < 3; ++j) {
        const Index node = g.face(f, j);
        const double* um = mesh_velocity ? mesh_velocity + 3 * node : nullptr;
        double us_mesh = um ? um[0] * s[0] + um[1] * s[1] + um[2] * s[2] : 0.0;
        if (mesh_flux) us_mesh = mesh_flux->face[gi][static_cast<std::size_t>(3 * f + j)];
        const double* v = pp + n_prim * node;
        const double* wn = wp + 5 * node;
        if (wall) {
          const double p = v[3];
          gf[j][0] = 0.0;
          gf[j][1] = p * s[0];
          gf[j][2] = p * s[1];
          gf[j][3] = p * s[2];
          gf[j][4] = g.kind == BoundaryKind::moving_wall ? p * us_mesh : 0.0;
        } else {
          const Primitive& b = fs[static_cast<std::size_t>(g.face_local(f, j))];
          state_flux(b.rho, b.u, b.p, s, us_mesh, gf[j]);
          const double us = b.u[0] * s[0] + b.u[1] * s[1] + b.u[2] * s[2];
          const double rho_e =
              b.p / (gamma - 1.0) + 0.5 * b.rho * (b.u[0] * b.u[0] + b.u[1] * b.u[1] + b.u[2] * b.u[2]);
          gf[j][4] = rho_e * (us - us_mesh) + b.p * us;
        }
        if (g.kind != BoundaryKind::extrapolate) {
          const double us = v[0] * s[0] + v[1] * s[1] + v[2] * s[2];
          const double rel = us - us_mesh;
          ff[j][0] = wn[0] * rel;
          for (int c = 1; c < 4; ++c) ff[j][c] = wn[c] * rel + v[3] * s[c - 1];
          ff[j][4] = wn[4] * rel + v[3] * us;
        }
      }
      // Exact Galerkin closure with boundary flux G and interior flux F (docs/flow-method.md):
      // S . [(2 F_i - F_j - F_l)/24 + (2 G_i + G_j + G_l)/12]; for G = F this is (6 F_i + F_j + F_l)/24.
      for (int j = 0; j < 3; ++j) {
        double* qn = qp + 5 * g.face(f, j);
        for (int c = 0; c < 5; ++c) {
          const double gsum = gf[0][c] + gf[1][c] + gf[2][c];
          if (g.kind != BoundaryKind::extrapolate) {
            const double fsum = ff[0][c] + ff[1][c] + ff[2][c];
            qn[c] += (3.0 * ff[j][c] - fsum) / 24.0 + (gf[j][c] + gsum) / 12.0;
          } else {
            qn[c] += (5.0 * gf[j][c] + gsum) / 24.0;
          }
        }
      }
    }
  }
}

}  // namespace del::fluid
