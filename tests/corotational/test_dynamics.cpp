// Explicit dynamics of the corotational plate: the five-stage scheme's stability bound, the
// stable-step remedy, free vibration against the linear modes, energy conservation, hardening.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <chrono>
#include <complex>

#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/mass.hpp"
#include "libdel/structure/corotational/mass_solver.hpp"
#include "libdel/structure/eigensolver.hpp"
#include "libdel/structure/modes.hpp"
#include "tests/structure/plate_cases.hpp"

using namespace del;
using namespace del::corotational;

namespace {

using structure::testing::aluminium;

Eigen::VectorXd frequencies(const structure::PlateMesh& mesh, const structure::PlateMaterial& mat,
                            const structure::SparseMatrix& mass, int count) {
  const auto dofs = structure::DofMap::clamped(mesh);
  const auto k = structure::restrict(structure::assemble_stiffness(mesh, mat), dofs);
  const auto pairs = structure::lowest_eigenpairs(k, structure::restrict(mass, dofs), count);
  return pairs.values.cwiseSqrt() / (2 * M_PI);
}

// The remedy delrun uses by default (README.md, "Stable step"): rotary inertia x6; and the
// optional in-plane mass scaling (x16), which keeps the linear modes but not the large-amplitude
// response (large_amplitude_first_bending_hardens).
constexpr MassScaling remedy{6.0, 1.0};
constexpr MassScaling remedy_in_plane{6.0, 16.0};

// Free vibration from a velocity kick in linear mode `mode`: period of the modal coordinate
// eta = phi^T M q from its zero crossings (linearly interpolated), over `half_periods` half
// periods; also the largest relative deviation of the total energy from its start.
struct FreeVibration {
  double frequency_hz = 0, energy_drift = 0, peak_tip = 0;
  double seconds = 0;
  long steps = 0;
};

FreeVibration free_vibration(const structure::PlateMesh& mesh, const structure::PlateMaterial& mat,
                             const structure::PlateModes& modes, int mode, double eta_dot, int half_periods, double dt,
                             double duration = 0, const MassScaling& scaling = remedy) {
  const CorotationalPlate plate(mesh, mat);
  ExplicitDynamics dyn(plate, scaled_mass(mesh, mat, scaling));
  PlateState s = dyn.rest();
  const Eigen::VectorXd phi = modes.shapes.col(mode);
  s.v = eta_dot * phi;
  const Eigen::VectorXd mphi = modes.mass * phi;
  Energies e;
  const double e0 = dyn.kinetic_energy(s.v);
  FreeVibration out;
  std::vector<double> crossings;
  double eta_prev = 0, t_prev = 0;
  const auto start = std::chrono::steady_clock::now();
  while ((duration > 0 && s.time < duration) || (duration <= 0 && static_cast<int>(crossings.size()) < half_periods)) {
    dyn.step(s, dt, {}, e);
    ++out.steps;
    const double eta = mphi.dot(s.q);
    if (out.steps > 1 && eta_prev * eta < 0) crossings.push_back(t_prev + dt * eta_prev / (eta_prev - eta));
    eta_prev = eta;
    t_prev = s.time;
    out.energy_drift = std::max(out.energy_drift, std::abs((e.kinetic + e.strain) / e0 - 1));
    for (Index i = 0; i < mesh.n_nodes(); ++i) out.peak_tip = std::max(out.peak_tip, std::abs(s.q(5 * i + 2)));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Each crossing is half a period after the previous: the mean over the measured crossings.
  if (crossings.size() >= 2)
    out.frequency_hz = 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(five_stage_scheme_is_stable_up_to_omega_dt_4) {
  auto P = [](std::complex<double> z) {
    std::complex<double> w = 1;
    for (const double a : rk5_alpha) w = 1.0 + a * z * w;
    return std::abs(w);
  };
  for (double y = 0.01; y <= rk5_imaginary_limit; y += 0.01) BOOST_TEST(P({0, y}) <= 1 + 1e-14);
  BOOST_TEST(P({0, rk5_imaginary_limit * 1.01}) > 1.0);
}

BOOST_AUTO_TEST_CASE(stable_step_remedy_keeps_the_first_eight_frequencies) {
  // The thickness-shear and membrane limits and the remedy. FX-35 tunnel plate (4 mm) on
  // 12 x 12 cells. Expected: the physical limits near 2.6-2.8 us (README of libdel/structure:
  // omega_max ~ 1.2e6 rad/s); with rotary inertia x6 and in-plane mass x16 the first eight
  // frequencies move by less than 0.1 % (the flat plate's bending modes do not involve the
  // in-plane mass at all; the rotary inertia is an O((h k)^2) correction) while the step grows
  // by sqrt(6) = 2.4 at least.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 12, 12);
  const auto mat = aluminium(0.004);
  const auto dofs = structure::DofMap::clamped(mesh);
  const auto k0 = structure::assemble_stiffness(mesh, mat);
  const auto m1 = scaled_mass(mesh, mat, {}), m2 = scaled_mass(mesh, mat, remedy_in_plane);
  const auto l1 = highest_frequencies(k0, m1, dofs), l2 = highest_frequencies(k0, m2, dofs);
  const Eigen::VectorXd f1 = frequencies(mesh, mat, m1, 8), f2 = frequencies(mesh, mat, m2, 8);
  BOOST_TEST_MESSAGE("FX-35 4 mm 12x12: physical omega_max in-plane "
                     << l1.in_plane << ", out-of-plane " << l1.out_of_plane << " rad/s -> dt " << stable_step(l1.max())
                     << " s; remedy: " << l2.in_plane << ", " << l2.out_of_plane << " -> dt " << stable_step(l2.max())
                     << " s");
  BOOST_TEST_MESSAGE("first eight (Hz) physical: " << f1.transpose());
  BOOST_TEST_MESSAGE("first eight (Hz) remedy:   " << f2.transpose());
  BOOST_TEST_MESSAGE("relative change:           " << (f2.cwiseQuotient(f1).array() - 1).matrix().transpose());
  BOOST_TEST(((f2.cwiseQuotient(f1).array() - 1).abs() < 1e-3).all());
  BOOST_TEST(stable_step(l2.max()) > 2.4 * stable_step(l1.max()));
  // The default remedy (rotary only) lifts the thickness-shear limit above the membrane one.
  const auto m3 = scaled_mass(mesh, mat, remedy);
  const auto l3 = highest_frequencies(k0, m3, dofs);
  const Eigen::VectorXd f3 = frequencies(mesh, mat, m3, 8);
  BOOST_TEST_MESSAGE("rotary x6 only: omega_max " << l3.in_plane << ", " << l3.out_of_plane << " -> dt "
                                                  << stable_step(l3.max()) << " s; change "
                                                  << (f3.cwiseQuotient(f1).array() - 1).matrix().transpose());
  BOOST_TEST(((f3.cwiseQuotient(f1).array() - 1).abs() < 1e-3).all());
  BOOST_TEST(l3.out_of_plane < l3.in_plane);
}

BOOST_AUTO_TEST_CASE(small_amplitude_frequencies_match_the_linear_modes) {
  // docs/verification.md Structure 4: the first four modes of the FX-35 (coarse 6 x 6 cells, 4 mm) kicked
  // one at a time with a tip amplitude ~1e-5 of the span: frequencies within 0.5 % of the linear
  // modes (K0, unscaled M). Expected error: the remedy's < 0.1 % plus the scheme's phase error
  // (omega dt)^2/... < 1e-6 at this step.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 6, 6);
  const auto mat = aluminium(0.004);
  const auto modes = structure::plate_modes(mesh, mat, 4);
  const auto dofs = structure::DofMap::clamped(mesh);
  // With the in-plane mass scaled too (linear bending modes do not involve it; it doubles the step
  // and halves this test's run time).
  const double dt = stable_step(
      highest_frequencies(structure::assemble_stiffness(mesh, mat), scaled_mass(mesh, mat, remedy_in_plane), dofs)
          .max());
  for (int k = 0; k < 4; ++k) {
    const auto r = free_vibration(mesh, mat, modes, k, 1e-4, 4, dt, 0, remedy_in_plane);
    BOOST_TEST_MESSAGE("mode " << k + 1 << ": linear " << modes.frequency(k) << " Hz, nonlinear plate "
                               << r.frequency_hz << " Hz (" << 100 * (r.frequency_hz / modes.frequency(k) - 1)
                               << " %), dt " << dt << " s, " << r.steps << " steps in " << r.seconds << " s, peak |w| "
                               << r.peak_tip << " m, energy drift " << r.energy_drift);
    BOOST_TEST(std::abs(r.frequency_hz / modes.frequency(k) - 1) < 5e-3);
  }
}

BOOST_AUTO_TEST_CASE(energy_is_conserved_at_the_coupled_step) {
  // docs/verification.md Structure 4 (default-suite length; corotational_energy_long runs 100 periods):
  // FX-35 on 3 x 3 cells, kick in 1B with peak w_dot 0.05 m/s, dt = 1e-5 s (a coupled run's flow
  // step), 10 first-mode periods. The five-stage scheme is not symplectic: it damps an oscillation
  // of frequency omega by ~0.031 (omega dt)^4 per step, ~1e-15 per step for 1B here, and the
  // higher modes the kick's shape excites a little more: drift bound 1e-7.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 3, 3);
  const auto mat = aluminium(0.004);
  const auto modes = structure::plate_modes(mesh, mat, 1);
  const auto r = free_vibration(mesh, mat, modes, 0, 0.05, 0, 1e-5, 10 / modes.frequency(0));
  BOOST_TEST_MESSAGE("energy over 10 periods at dt 1e-5 s: max relative drift " << r.energy_drift << " (" << r.steps
                                                                                << " steps, " << r.seconds << " s)");
  BOOST_TEST(r.energy_drift < 1e-7);
}

BOOST_AUTO_TEST_CASE(large_amplitude_first_bending_hardens) {
  // Large-amplitude free vibration of the FX-35 (4 x 4 cells, 4 mm) in 1B with a tip amplitude of
  // ~0.12 m (15 % of the span, 30 plate thicknesses) against the small-amplitude frequency.
  // Expected sign: up (hardening). The first bending mode of a cantilever hardens because the
  // curvature (geometric) nonlinearity outweighs the inertia of the axial shortening (Crespo da
  // Silva and Glynn, J. Struct. Mech. 6 (1978) 437-448, first mode), and a plate clamped along a
  // chord adds membrane stretching: bending across the span at the swept, tapered root stretches
  // the mid-surface. With physical masses (the remedy's in-plane scaling multiplies exactly the
  // shortening inertia that softens, so it is left out here) the shift must exceed +0.2 %, far
  // above the < 0.01 % small-amplitude error measured above.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 4, 4);
  const auto mat = aluminium(0.004);
  const auto modes = structure::plate_modes(mesh, mat, 1);
  const auto dofs = structure::DofMap::clamped(mesh);
  const MassScaling rotary_only = remedy;
  const double dt = stable_step(
      highest_frequencies(structure::assemble_stiffness(mesh, mat), scaled_mass(mesh, mat, rotary_only), dofs).max());
  const auto small = free_vibration(mesh, mat, modes, 0, 1e-4, 5, dt, 0, rotary_only);
  // eta_dot for a tip amplitude A: |w_tip| = A at eta = eta_dot/omega.
  double wmax = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i) wmax = std::max(wmax, std::abs(modes.shapes(5 * i + 2, 0)));
  const double eta_dot = 0.12 / wmax * modes.omega(0);
  const auto large = free_vibration(mesh, mat, modes, 0, eta_dot, 5, dt, 0, rotary_only);
  const auto large_scaled = free_vibration(mesh, mat, modes, 0, eta_dot, 5, dt, 0, remedy_in_plane);
  BOOST_TEST_MESSAGE("1B small amplitude "
                     << small.frequency_hz << " Hz; tip amplitude " << large.peak_tip << " m: " << large.frequency_hz
                     << " Hz (" << 100 * (large.frequency_hz / small.frequency_hz - 1)
                     << " %); with in-plane mass x16: " << large_scaled.frequency_hz << " Hz ("
                     << 100 * (large_scaled.frequency_hz / small.frequency_hz - 1) << " %); energy drift "
                     << large.energy_drift);
  BOOST_TEST(large.frequency_hz > 1.002 * small.frequency_hz);
  // Why in-plane mass scaling is not the default: it turns this hardening into softening.
  BOOST_TEST(large_scaled.frequency_hz < large.frequency_hz);
}

BOOST_AUTO_TEST_CASE(mass_solver_inverts_the_scaled_mass) {
  // The time loop's M^-1 (mass_solver.hpp: one LDLT of the node matrix for the 5 fields) must
  // solve the scaled consistent mass to round-off: residual |M x - f| <= 1e-12 |f| (M is well
  // conditioned, cond ~ 1e2 for the linear triangle's mass times the field factors' ratio
  // (h^2/12 x 6 = 8e-6), so round-off stays ~1e-16 x cond in each field); the general path (a
  // mass that couples two fields) must give the same answer as the plain LDLT.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 6, 6);
  const auto mat = aluminium(0.004);
  const auto dofs = structure::DofMap::clamped(mesh);
  const auto m = scaled_mass(mesh, mat, remedy_in_plane);
  const MassSolver fast(m, dofs);
  BOOST_TEST(fast.nodal());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh.n_dofs());
  for (Index i = 0; i < f.size(); ++i)
    if (dofs.reduced(i) >= 0) f(i) = std::sin(0.37 * static_cast<double>(i)) * (i % 5 < 3 ? 1.0 : 1e-3);
  Eigen::VectorXd x;
  fast.solve(f, x);
  const Eigen::VectorXd r = dofs.restrict(m * x) - dofs.restrict(f);
  BOOST_TEST_MESSAGE("node-matrix mass solve: relative residual " << r.norm() / f.norm());
  BOOST_TEST(r.norm() < 1e-12 * f.norm());
  for (Index i = 0; i < f.size(); ++i)
    if (dofs.reduced(i) < 0) BOOST_TEST(x(i) == 0.0);
  // A field coupling (u of the last node with w of the one before, both free tip nodes) forces
  // the general path.
  const Index a = mesh.n_nodes() - 1, b = mesh.n_nodes() - 2;
  BOOST_REQUIRE(dofs.reduced(5 * a) >= 0 && dofs.reduced(5 * b) >= 0);
  structure::SparseMatrix mc = m;
  mc.coeffRef(5 * a + 0, 5 * b + 2) += 1e-3 * m.coeff(5 * a, 5 * a);
  mc.coeffRef(5 * b + 2, 5 * a + 0) += 1e-3 * m.coeff(5 * a, 5 * a);
  const MassSolver general(mc, dofs);
  BOOST_TEST(!general.nodal());
  Eigen::VectorXd xg;
  general.solve(f, xg);
  const Eigen::VectorXd rg = dofs.restrict(mc * xg) - dofs.restrict(f);
  BOOST_TEST(rg.norm() < 1e-12 * f.norm());
}

BOOST_AUTO_TEST_CASE(selective_in_plane_mass_lifts_the_membrane_limit_and_keeps_the_physics) {
  // The larger-step remedy (mass.hpp, Olovsson et al. 2005): rotary x6 plus the selective in-plane
  // mass beta = 2.5, FX-35 4 mm. Expected:
  // - the in-plane omega_max falls below the out-of-plane one (the short membrane waves get up to
  //   1 + 4 beta = 11 times their mass), so the step is set by the rotary-scaled thickness shear:
  //   more than twice the rotary-only step (membrane-bound) on this mesh;
  // - the first eight linear frequencies are those of the rotary-only mass: the flat plate's
  //   bending modes do not involve u, v (to the eigensolver's ~1e-9; bound 1e-7);
  // - the large-amplitude 1B frequency (tip ~0.11 m, 15 % of the span, where the inertia of the
  //   membrane shortening matters: in-plane mass x16 moves it by -7 points) stays within 0.5 % of
  //   the physical-mass one: the added mass acts on the velocity differences across an element,
  //   O(beta (h_e/L)^2) of the shortening inertia; the 4 x 4 cells make h_e/L = 1/4, the
  //   pessimistic end (docs/structure-method.md has the finer meshes).
  const structure::PlateMaterial mat = aluminium(0.004);
  const MassScaling selective{6.0, 1.0, 2.5};
  {
    const auto mesh = structure::testing::wing(structure::testing::fx35, 12, 12);
    const auto dofs = structure::DofMap::clamped(mesh);
    const auto k0 = structure::assemble_stiffness(mesh, mat);
    const auto m_rot = scaled_mass(mesh, mat, remedy), m_sel = scaled_mass(mesh, mat, selective);
    const auto l_rot = highest_frequencies(k0, m_rot, dofs), l_sel = highest_frequencies(k0, m_sel, dofs);
    const Eigen::VectorXd f_rot = frequencies(mesh, mat, m_rot, 8), f_sel = frequencies(mesh, mat, m_sel, 8);
    BOOST_TEST_MESSAGE("FX-35 12x12 omega_max in-plane / out-of-plane (rad/s): rotary x6 "
                       << l_rot.in_plane << " / " << l_rot.out_of_plane << " -> dt " << stable_step(l_rot.max())
                       << " s; + selective 2.5 " << l_sel.in_plane << " / " << l_sel.out_of_plane << " -> dt "
                       << stable_step(l_sel.max()) << " s");
    BOOST_TEST_MESSAGE("first eight, relative change from rotary x6: "
                       << (f_sel.cwiseQuotient(f_rot).array() - 1).matrix().transpose());
    BOOST_TEST(l_sel.in_plane < l_sel.out_of_plane);
    BOOST_TEST(stable_step(l_sel.max()) > 2.0 * stable_step(l_rot.max()));
    BOOST_TEST(((f_sel.cwiseQuotient(f_rot).array() - 1).abs() < 1e-7).all());
    BOOST_TEST(MassSolver(m_sel, dofs).node_matrices() == 2);
  }
  const auto mesh = structure::testing::wing(structure::testing::fx35, 4, 4);
  const auto modes = structure::plate_modes(mesh, mat, 1);
  const auto dofs = structure::DofMap::clamped(mesh);
  const auto k0 = structure::assemble_stiffness(mesh, mat);
  double wmax = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i) wmax = std::max(wmax, std::abs(modes.shapes(5 * i + 2, 0)));
  const double eta_dot = 0.12 / wmax * modes.omega(0);
  const double dt_rot = stable_step(highest_frequencies(k0, scaled_mass(mesh, mat, remedy), dofs).max());
  const double dt_sel = stable_step(highest_frequencies(k0, scaled_mass(mesh, mat, selective), dofs).max());
  const auto small = free_vibration(mesh, mat, modes, 0, 1e-4, 5, dt_sel, 0, selective);
  const auto large_rot = free_vibration(mesh, mat, modes, 0, eta_dot, 5, dt_rot, 0, remedy);
  const auto large_sel = free_vibration(mesh, mat, modes, 0, eta_dot, 5, dt_sel, 0, selective);
  BOOST_TEST_MESSAGE("FX-35 4x4 1B: small amplitude "
                     << small.frequency_hz << " Hz (linear " << modes.frequency(0) << "); tip " << large_rot.peak_tip
                     << " m: rotary x6 " << large_rot.frequency_hz << " Hz (dt " << dt_rot << " s, " << large_rot.steps
                     << " steps), + selective " << large_sel.frequency_hz << " Hz (dt " << dt_sel << " s, "
                     << large_sel.steps << " steps): " << 100 * (large_sel.frequency_hz / large_rot.frequency_hz - 1)
                     << " %; hardening " << 100 * (large_rot.frequency_hz / modes.frequency(0) - 1) << " % vs "
                     << 100 * (large_sel.frequency_hz / small.frequency_hz - 1) << " %; energy drift "
                     << large_sel.energy_drift);
  BOOST_TEST(std::abs(small.frequency_hz / modes.frequency(0) - 1) < 1e-3);
  BOOST_TEST(std::abs(large_sel.frequency_hz / large_rot.frequency_hz - 1) < 5e-3);
  BOOST_TEST(large_sel.energy_drift < 1e-5);
}
