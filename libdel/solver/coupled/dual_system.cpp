#include "libdel/solver/coupled/dual_system.hpp"

#include <sstream>

#include "libdel/core/cpu_timer.hpp"
#include "libdel/core/error.hpp"

namespace del::coupled {

DualSystem::DualSystem(fluid::DualTimeFlow& flow, const Parts& parts, double gamma, double dt, int couple_every,
                       const RankLayout& layout)
    : flow_(flow), parts_(parts), gamma_(gamma), dt_(dt), couple_every_(couple_every) {
  const bool any = parts.plate || parts.dynamics || parts.wing || parts.motion;
  const bool all = parts.plate && parts.dynamics && parts.wing && parts.motion;
  DEL_CHECK(!any || all, "dual system: give all of plate, dynamics, wing and motion, or none (rigid)");
  DEL_REQUIRE(dt > 0, "dual time step " << dt << " s must be positive");
  DEL_REQUIRE(couple_every >= 1, "--couple-every " << couple_every << " must be at least 1");
  if (layout.local_to_global.empty()) return;
  rows_ = RankRows(layout, flow.topology().n_nodes, parts.wing ? parts.wing->n_surface() : 0, "dual system");
  n_whole_ = static_cast<Index>(layout.x_global->rows());
}

void DualSystem::energies_of_state() {
  {
    CpuScope t(timings_.coupling);
    parts_.wing->aero_load(s_.s.q, surface_state(), gamma_, f_air_);
  }
  s_.f = f_air_;  // the load at the state, for the plate rule's force average
  CpuScope t(timings_.structure);
  e_.kinetic = parts_.dynamics->kinetic_energy(s_.s.v);
  e_.strain = parts_.dynamics->plate().strain_energy(s_.s.q);
  e_.air_power = f_air_.dot(s_.s.v);
}

void DualSystem::set_state(const CoupledState& s) {
  // w (and w_prev) of the flow's (local) nodes, x (and x_prev) of the whole mesh.
  const Index n_whole = !rows_.partitioned() ? flow_.topology().n_nodes : n_whole_;
  DEL_REQUIRE(s.w.cols() == flow_.topology().n_nodes && s.x.rows() == n_whole,
              "coupled state of " << s.w.cols() << " flow nodes and " << s.x.rows() << " positions for a mesh of "
                                  << flow_.topology().n_nodes);
  time_ = s.time;
  step_ = s.step;
  w_ = s.w;
  x_ = s.x;
  e_.air_work = s.air_work;
  refresh_ghosts();
  {
    CpuScope t(timings_.flow);
    if (s.w_prev.size() > 0) {
      x_before_ = s.x_prev;
      flow_.start(local_rows(s.x_prev, xl2_), s.w_prev, local_rows(s.x, xl_), w_, dt_);
    } else {
      x_before_.resize(0, 3);
      flow_.start(local_rows(s.x, xl_), w_);
    }
  }
  if (!rigid()) {
    const Index nd = parts_.plate->n_dofs();
    DEL_REQUIRE(s.q.size() == nd && s.v.size() == nd,
                "coupled state has " << s.q.size() << " plate freedoms, the plate " << nd);
    s_.s.q = s.q;
    s_.s.v = s.v;
    s_.s.time = s.time;
    parts_.motion->restore(s.motion);
    if (s.a.size() == nd) {
      s_.a = s.a;
    } else {  // a run's start: the acceleration the equation of motion gives under the air's load
      parts_.wing->aero_load(s_.s.q, surface_state(), gamma_, f_air_);
      (void)parts_.dynamics->equilibrium_acceleration(s_.s.q, f_air_, s_.a);
    }
    energies_of_state();
  }
  start_ = state();
}

CoupledState DualSystem::state() const {
  CoupledState s;
  s.time = time_;
  s.step = step_;
  s.w = w_;
  s.x = x_;
  s.air_work = e_.air_work;
  if (flow_.bdf2()) {
    s.w_prev = flow_.state_before();  // the flow's (local) nodes, like w
    s.x_prev = x_before_;             // the whole mesh, like x
  }
  if (!rigid()) {
    s.q = s_.s.q;
    s.v = s_.s.v;
    s.a = s_.a;
    s.motion = parts_.motion->state();
  }
  return s;
}

void DualSystem::check_cells(const motion::VolumeReport& v, double t) {
  volumes_ = v;
  if (v.ok()) return;
  std::ostringstream os;
  os << "a fluid cell inverted at t = " << t << " s (step " << step_ + 1 << ", inner iterations): " << v.describe();
  // Found alike on every rank (the plate and the motion are replicated): all ranks save together.
  throw CellInversion(os.str());
}

void DualSystem::step(double dt) {
  DEL_CHECK(dt > 0, "internal error: dual step: dt = " << dt << " must be positive");
  start_ = state();
  const double t0 = time_, t1 = t0 + dt;
  const auto& opt = flow_.dual_options();
  {
    CpuScope t(timings_.flow);
    flow_.begin_step(dt);
  }
  inner_ = {};
  newton_ = 0;
  double first = -1, last = 0;
  bool converged = false;
  if (rigid()) {
    CpuScope t(timings_.flow);
    const auto rep = flow_.solve(w_);
    inner_.iterations = rep.iterations;
    first = rep.first;
    last = rep.last;
  } else {
    {
      CpuScope t(timings_.motion);
      parts_.motion->begin_step(t0, x_);
    }
    const fluid::State* w_iter = &w_;  // the surface state of the current iterate (set below)
    const corotational::EndLoad load = [&](const Eigen::VectorXd& q, Eigen::VectorXd& f) {
      CpuScope t(timings_.coupling);
      parts_.wing->aero_load(q, *w_iter, gamma_, f);
    };
    while (!converged && inner_.iterations < opt.inner_max) {
      {
        CpuScope t(timings_.coupling);
        w_iter = &surface_state();  // gathered once per coupling (collective), not inside Newton
      }
      {
        CpuScope t(timings_.structure);
        const bool later = inner_.couplings > 0;  // the step's later solves: the previous iterate, its tangent
        const auto rep = parts_.dynamics->step(s_, dt, load, end_, later ? &end_.s.q : nullptr, later);
        newton_ += rep.iterations;
      }
      {
        CpuScope t(timings_.coupling);
        parts_.wing->place_surface(end_.s.q, x_);
      }
      {
        CpuScope t(timings_.motion);
        check_cells(parts_.motion->move_stage(t1, x_).volumes, t1);
      }
      ++inner_.couplings;
      CpuScope t(timings_.flow);
      flow_.set_end_mesh(local_rows(x_, xl_));
      for (int j = 0; j < couple_every_ && inner_.iterations < opt.inner_max; ++j) {
        const double r = flow_.iterate(w_, first > 0 ? opt.inner_drop * first : 0.0);
        if (first < 0) first = r;
        last = r;
        ++inner_.iterations;
        if (inner_.iterations > 1 && r <= opt.inner_drop * first) {
          converged = true;
          break;
        }
      }
    }
  }
  {
    CpuScope t(timings_.flow);
    refresh_ghosts();  // the outputs and the level kept for BDF2 read the ghosts too
    flow_.end_step(w_);
  }
  x_before_ = start_.x;
  inner_.drop = first > 0 ? last / first : 0.0;
  residual_ = last;
  time_ = t1;
  ++step_;
  if (rigid()) return;
  const Eigen::VectorXd q0 = s_.s.q, f0 = f_air_;
  std::swap(s_, end_);
  energies_of_state();
  e_.air_work += 0.5 * (s_.s.q - q0).dot(f0 + f_air_);
}

}  // namespace del::coupled
