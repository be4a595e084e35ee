// Jameson-Mavriplis artificial dissipation on edges (see kernels.hpp for the formulas).
#include <algorithm>
#include <cmath>

#include "libdel/fluid/kernels.hpp"

namespace del::fluid {

void dissipation_laplacian(const EdgeTopology& topo, const State& w, const std::vector<double>& prim, State& lap,
                           std::vector<double>& sensor, std::vector<double>& sensor_den) {
  const Index n = static_cast<Index>(w.cols());
  lap.setZero(n_vars, n);
  sensor.assign(static_cast<std::size_t>(n), 0.0);
  sensor_den.assign(static_cast<std::size_t>(n), 0.0);
  const Index* ep = topo.edge.data();
  const double* wp = w.data();
  const double* pp = prim.data();
  double* lp = lap.data();
  double* num = sensor.data();
  double* den = sensor_den.data();
  for (Index e = 0; e < topo.n_edges(); ++e) {
    const Index i = ep[2 * e], k = ep[2 * e + 1];
    for (int c = 0; c < 5; ++c) {
      const double dw = wp[5 * k + c] - wp[5 * i + c];
      lp[5 * i + c] += dw;
      lp[5 * k + c] -= dw;
    }
    const double pi = pp[n_prim * i + 3], pk = pp[n_prim * k + 3];
    num[i] += pk - pi;
    num[k] += pi - pk;
    den[i] += pk + pi;
    den[k] += pk + pi;
  }
  for (Index i = 0; i < n; ++i) num[i] = std::fabs(num[i]) / den[i];
}

namespace {

template <bool moving, bool sensor_max>
void dissipation_impl(const EdgeTopology& topo, const EdgeGeometry& geom, const double* wp, const double* pp,
                      const double* up, const double* lp, const double* nu, double k2, double k4, double* dp) {
  const Index* ep = topo.edge.data();
  const double* eta = geom.eta.data();
  const double* en = geom.eta_norm.data();
  for (Index e = 0; e < topo.n_edges(); ++e) {
    const Index i = ep[2 * e], k = ep[2 * e + 1];
    const double ex = eta[3 * e], ey = eta[3 * e + 1], ez = eta[3 * e + 2];
    const double* vi = pp + n_prim * i;
    const double* vk = pp + n_prim * k;
    double un = 0.5 * ((vi[0] + vk[0]) * ex + (vi[1] + vk[1]) * ey + (vi[2] + vk[2]) * ez);
    if constexpr (moving)
      un -= 0.5 * ((up[3 * i] + up[3 * k]) * ex + (up[3 * i + 1] + up[3 * k + 1]) * ey +
                   (up[3 * i + 2] + up[3 * k + 2]) * ez);
    const double lambda = std::fabs(un) + 0.5 * (vi[4] + vk[4]) * en[e];
    const double eps2 = sensor_max ? k2 * std::max(nu[i], nu[k]) : 0.5 * k2 * (nu[i] + nu[k]);
    const double eps4 = std::max(0.0, k4 - eps2);
    const double c2 = lambda * eps2, c4 = lambda * eps4;
    for (int c = 0; c < 5; ++c) {
      const double d = c2 * (wp[5 * k + c] - wp[5 * i + c]) - c4 * (lp[5 * k + c] - lp[5 * i + c]);
      dp[5 * i + c] += d;
      dp[5 * k + c] -= d;
    }
  }
}

}  // namespace

void dissipation_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w,
                      const std::vector<double>& prim, const double* mesh_velocity, const State& lap,
                      const std::vector<double>& sensor, double k2, double k4, State& d, bool sensor_max) {
  d.setZero(n_vars, w.cols());
  const double* um = mesh_velocity;
  const double *wp = w.data(), *pp = prim.data(), *lp = lap.data(), *nu = sensor.data();
  if (um && sensor_max)
    dissipation_impl<true, true>(topo, geom, wp, pp, um, lp, nu, k2, k4, d.data());
  else if (um)
    dissipation_impl<true, false>(topo, geom, wp, pp, um, lp, nu, k2, k4, d.data());
  else if (sensor_max)
    dissipation_impl<false, true>(topo, geom, wp, pp, nullptr, lp, nu, k2, k4, d.data());
  else
    dissipation_impl<false, false>(topo, geom, wp, pp, nullptr, lp, nu, k2, k4, d.data());
}

}  // namespace del::fluid
