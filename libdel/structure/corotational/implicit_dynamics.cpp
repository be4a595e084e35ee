#include "libdel/structure/corotational/implicit_dynamics.hpp"

#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"

namespace del::corotational {

AlphaParameters::AlphaParameters(double rho)
    : am((2 * rho - 1) / (rho + 1)),
      af(rho / (rho + 1)),
      gamma(0.5 - am + af),
      beta(0.25 * (1 - am + af) * (1 - am + af)) {}

ImplicitDynamics::ImplicitDynamics(const CorotationalPlate& plate, const structure::SparseMatrix& mass,
                                   const ImplicitOptions& options)
    : plate_(plate), mass_(mass), dofs_(structure::DofMap::clamped(plate.mesh())), opt_(options) {
  DEL_REQUIRE(mass.rows() == plate.n_dofs() && mass.cols() == plate.n_dofs(),
              "plate mass is " << mass.rows() << " x " << mass.cols() << " for " << plate.n_dofs() << " freedoms");
  DEL_REQUIRE(opt_.max_iterations >= 1 && opt_.tolerance > 0, "implicit plate: max_iterations "
                                                                  << opt_.max_iterations << " and tolerance "
                                                                  << opt_.tolerance << " must be positive");
  DEL_REQUIRE(opt_.rho_inf >= 0 && opt_.rho_inf <= 1,
              "implicit plate: the spectral radius rho_inf " << opt_.rho_inf << " must be in [0, 1]");
  mass_free_ = structure::restrict(mass_, dofs_);
  // Round-off of the internal force (see step): eps E h L_max per freedom, with a margin of 100.
  const auto& nodes = plate.mesh().nodes;
  const double size = std::max(nodes.cwiseAbs().maxCoeff(), 1e-300);
  noise_ = 100 * 2.2e-16 * plate.material().youngs_modulus * plate.material().thickness * size *
           std::sqrt(static_cast<double>(dofs_.n_free()));
}

ImplicitState ImplicitDynamics::rest() const {
  ImplicitState r;
  r.s.q = Eigen::VectorXd::Zero(plate_.n_dofs());
  r.s.v = r.s.q;
  r.a = r.s.q;
  return r;
}

double ImplicitDynamics::equilibrium_acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& f_ext,
                                                  Eigen::VectorXd& a) const {
  Eigen::VectorXd f_int;
  const double u = plate_.internal_force(q, f_int);
  Eigen::SimplicialLDLT<structure::SparseMatrix> m(mass_free_);
  DEL_CHECK(m.info() == Eigen::Success, "implicit plate: the mass matrix is not positive definite");
  a = dofs_.expand(m.solve(dofs_.restrict(f_ext - f_int)));
  return u;
}

NewtonReport ImplicitDynamics::step(const ImplicitState& start, double dt, const EndLoad& load, ImplicitState& end,
                                    const Eigen::VectorXd* guess, bool reuse_tangent) {
  DEL_CHECK(dt > 0, "internal error: implicit plate step dt = " << dt);
  DEL_CHECK(&start != &end, "internal error: implicit plate step: start and end alias");
  const Index n = plate_.n_dofs();
  const AlphaParameters g(opt_.rho_inf);
  const double c = (1 - g.am) / ((1 - g.af) * g.beta * dt * dt);
  const Eigen::VectorXd& q0 = start.s.q;
  const Eigen::VectorXd& v0 = start.s.v;
  const Eigen::VectorXd& a0 = start.a;
  // a[n+1](q) = (q - pred) / (beta dt^2), and the inertia of the averaged balance over (1 - af),
  // M ((1 - am) a[n+1] + am a0) / (1 - af) = c M (q - base).
  const Eigen::VectorXd pred = q0 + dt * v0 + ((0.5 - g.beta) * dt * dt) * a0;
  const Eigen::VectorXd base = pred - (g.am / ((1 - g.af) * c)) * a0;
  // The start's share of the force average, af/(1 - af) F[n] (free freedoms): F[n] from the
  // start's load and internal force, not from M a[n], which the average does not make equal.
  Eigen::VectorXd f_start;
  (void)plate_.internal_force(q0, f_start);
  f_start = -f_start;
  if (start.f.size() == n) {
    f_start += start.f;
  } else if (load) {  // the start's load not given: the hook's at q0
    Eigen::VectorXd f0;
    load(q0, f0);
    f_start += f0;
  }
  const Eigen::VectorXd share = (g.af / (1 - g.af)) * dofs_.restrict(f_start);
  // Start: the given guess, else the constant-velocity predictor q0 + dt v0. Not the Taylor
  // predictor with dt^2/2 a0: at large amplitudes a0 carries the noise of the stiff membrane
  // modes, and the Taylor start put the membrane far out of equilibrium (FX-35 tiny plate, dual
  // run at 0.25 kg/m^3, tip plunge 0.24 root chords, average acceleration: 15 to 27 Newton
  // iterations a step, the limit of 25 exceeded, where q0 + dt v0 needs 5 to 8).
  Eigen::VectorXd q = guess ? *guess : Eigen::VectorXd(q0 + dt * v0);
  NewtonReport rep;
  f_ext_.setZero(n);
  // Residual r(q) = f_ext(q) - dU/dq - (c M (q - base) - share) on the free freedoms and its scale.
  auto residual = [&](const Eigen::VectorXd& qq, bool with_tangent, structure::SparseMatrix* k, double& scale) {
    if (load) load(qq, f_ext_);
    if (with_tangent)
      *k = plate_.tangent(qq, &f_int_);
    else
      (void)plate_.internal_force(qq, f_int_);
    // The dynamic term, inertia less the start's share: M a[n+1] at rho_inf = 1 (the scale of the
    // average-acceleration rule), whose two parts are each large and nearly cancel.
    const Eigen::VectorXd dynamic = c * dofs_.restrict(mass_ * (qq - base)) - share;
    const Eigen::VectorXd fe = dofs_.restrict(f_ext_), fi = dofs_.restrict(f_int_);
    scale = std::max(fe.norm() + fi.norm() + dynamic.norm(), 1e-300);
    return Eigen::VectorXd(fe - fi - dynamic);
  };
  structure::SparseMatrix k;
  double scale = 0;
  // The residual alone (internal force, ~50 times cheaper than the tangent) decides whether
  // another iteration is needed; the tangent is formed only for the iterations that solve.
  Eigen::VectorXd r = residual(q, false, nullptr, scale);
  for (int it = 0;; ++it) {
    const double e = r.norm() / scale;
    rep.residuals.push_back(e);
    rep.iterations = it;
    if (e < opt_.tolerance) {
      rep.converged = true;
      break;
    }
    // Round-off floor: the corotational force is computed from positions (reference + q), so its
    // round-off, ~1e-16 E h L per freedom, can exceed the relative tolerance at small amplitudes.
    // A residual that Newton no longer halves and that lies below `floor` (relative) or that
    // round-off estimate (absolute) is at the floor and accepted.
    if (it >= 1 && e > 0.5 * rep.residuals[static_cast<std::size_t>(it - 1)] && (e < opt_.floor || r.norm() < noise_))
      rep.converged = true;
    if (rep.converged || it == opt_.max_iterations) break;
    const bool slow = it >= 1 && e > 0.25 * rep.residuals[static_cast<std::size_t>(it - 1)];
    if (!reuse_tangent || !have_factor_ || factor_dt_ != dt || slow) {
      double s_k = 0;
      (void)residual(q, true, &k, s_k);  // the tangent at q (its residual is r again)
      const structure::SparseMatrix jac = structure::restrict(k, dofs_) + c * mass_free_;
      // The pattern of the tangent is that of the mesh (every element's 15 x 15 block, zeros
      // kept): analysed once, factorised numerically every time.
      if (!analysed_ || jac.nonZeros() != pattern_nonzeros_) {
        solver_.analyzePattern(jac);
        pattern_nonzeros_ = jac.nonZeros();
        analysed_ = true;
      }
      solver_.factorize(jac);
      DEL_CHECK(solver_.info() == Eigen::Success,
                "implicit plate: the tangent K + c M is singular at t = " << start.s.time + dt);
      have_factor_ = true;
      factor_dt_ = dt;
    }
    const Eigen::VectorXd dq = dofs_.expand(solver_.solve(r));
    // Backtracking on |r|: a full Newton step from a poor start (the membrane of a large step
    // along a bending shape is ~1e3 times stiffer than the bending) can overshoot; halving keeps
    // Newton's quadratic rate once it is close (the full step is then always taken).
    double lambda = 1.0, s_try = 0;
    Eigen::VectorXd q_try = q + dq, r_try = residual(q_try, false, nullptr, s_try);
    for (int h = 0; h < 8 && r_try.norm() > r.norm(); ++h) {
      lambda *= 0.5;
      q_try = q + lambda * dq;
      r_try = residual(q_try, false, nullptr, s_try);
    }
    q = q_try;
    r = r_try;
    scale = s_try;
  }
  if (!rep.converged) {
    std::ostringstream os;
    os << "implicit plate: Newton did not converge at t = " << start.s.time + dt << " s (relative residual "
       << rep.residuals.back() << " after " << opt_.max_iterations << " iterations; try a smaller step)";
    throw ComputeError(Failure::plate, os.str());
  }
  end.s.q = q;
  end.a = (q - pred) / (g.beta * dt * dt);
  for (Index i = 0; i < n; ++i)
    if (dofs_.reduced(i) < 0) end.a(i) = 0;
  end.s.v = v0 + dt * ((1 - g.gamma) * a0 + g.gamma * end.a);
  // The load at q (the last residual evaluated was q's), for the next step's average.
  if (load)
    end.f = f_ext_;
  else
    end.f.resize(0);
  end.s.time = start.s.time + dt;
  return rep;
}

double ImplicitDynamics::kinetic_energy(const Eigen::VectorXd& v) const { return 0.5 * v.dot(mass_ * v); }

}  // namespace del::corotational
