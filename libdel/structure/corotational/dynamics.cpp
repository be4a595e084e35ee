#include "libdel/structure/corotational/dynamics.hpp"

#include "libdel/core/error.hpp"

namespace del::corotational {

ExplicitDynamics::ExplicitDynamics(const CorotationalPlate& plate, const structure::SparseMatrix& mass)
    : plate_(plate),
      mass_(mass),
      dofs_(structure::DofMap::clamped(plate.mesh())),
      mass_solver_(mass_, dofs_) {}  // checks the sizes

PlateState ExplicitDynamics::rest() const {
  PlateState s;
  s.q = Eigen::VectorXd::Zero(plate_.n_dofs());
  s.v = Eigen::VectorXd::Zero(plate_.n_dofs());
  return s;
}

double ExplicitDynamics::net_force(const Eigen::VectorXd& q, const Eigen::VectorXd& f_ext, Eigen::VectorXd& f) const {
  const double u = plate_.internal_force(q, f);
  f = f_ext - f;
  for (Index i = 0; i < f.size(); ++i)
    if (dofs_.reduced(i) < 0) f(i) = 0;
  return u;
}

Eigen::VectorXd ExplicitDynamics::accelerate(const Eigen::VectorXd& f) const {
  Eigen::VectorXd a;
  mass_solver_.solve(f, a);
  return a;
}

void ExplicitDynamics::stage(int k, const PlateState& s0, const Eigen::VectorXd& force_prev, double dt,
                             PlateState& out) const {
  DEL_REQUIRE(k >= 0 && k < 5, "stage index " << k << " outside 0..4");
  const double a = rk5_alpha[k] * dt;
  // The stage velocity of stage k-1 is `out.v` on entry (s0.v for k = 0).
  const Eigen::VectorXd& v_prev = (k == 0) ? s0.v : out.v;
  out.q = s0.q + a * v_prev;
  if (&out == &s0 || &out.v == &force_prev) {
    out.v = s0.v + a * accelerate(force_prev);
  } else {
    mass_solver_.solve(force_prev, out.v);  // no allocation in the time loop
    out.v = s0.v + a * out.v;
  }
  out.time = s0.time + a;
}

double ExplicitDynamics::kinetic_energy(const Eigen::VectorXd& v) const { return 0.5 * v.dot(mass_ * v); }

void ExplicitDynamics::step(PlateState& s, double dt, const LoadFunction& load, Energies& energies) {
  const Index n = plate_.n_dofs();
  f_ext_.setZero(n);
  const PlateState s0 = s;
  PlateState st = s;
  for (int k = 0; k < 5; ++k) {
    // Net force of the previous stage's state (of the step's start for k = 0, which the previous
    // step already computed for its end-of-step energies when the state is the one it left).
    if (k == 0 && have_cache_ && cached_q_ == st.q && cached_time_ == st.time) {
      force_ = cached_force_;
    } else {
      if (load) load(st.q, st.time, f_ext_);
      (void)net_force(st.q, f_ext_, force_);
    }
    if (k == 0 && !have_power_) power_start_ = (load ? f_ext_.dot(s0.v) : 0.0);
    stage(k, s0, force_, dt, st);
  }
  s = st;
  s.time = s0.time + dt;
  // End-of-step force: the strain energy now, and stage 1 of the next step.
  if (load)
    load(s.q, s.time, f_ext_);
  else
    f_ext_.setZero(n);
  energies.strain = net_force(s.q, f_ext_, cached_force_);
  cached_q_ = s.q;
  cached_time_ = s.time;
  have_cache_ = true;
  const double power_end = load ? f_ext_.dot(s.v) : 0.0;
  energies.external_work += 0.5 * dt * (power_start_ + power_end);
  power_start_ = power_end;
  have_power_ = true;
  energies.kinetic = kinetic_energy(s.v);
}

}  // namespace del::corotational
