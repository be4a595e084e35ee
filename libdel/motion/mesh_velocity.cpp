#include "libdel/motion/mesh_velocity.hpp"

#include "libdel/core/error.hpp"

namespace del::motion {

MeshVelocity::MeshVelocity(Index n_nodes) : x_prev_(n_nodes, 3), x_start_(n_nodes, 3) {
  DEL_REQUIRE(n_nodes >= 0, "mesh velocity: negative node count " << n_nodes);
}

void MeshVelocity::begin_step(double t, const Points3& x) {
  DEL_REQUIRE(x.rows() == x_start_.rows(),
              "mesh velocity: " << x.rows() << " positions for " << x_start_.rows() << " nodes");
  if (have_start_) {
    DEL_REQUIRE(t > t_start_,
                "mesh velocity: step start " << t << " s not after the previous one " << t_start_ << " s");
    x_prev_.swap(x_start_);  // no allocation: the buffers trade places
    t_prev_ = t_start_;
    have_previous_ = true;
  }
  x_start_ = x;
  t_start_ = t;
  have_start_ = true;
}

void MeshVelocity::restore(int n_starts, double t_prev, const Points3& x_prev, double t_start, const Points3& x_start) {
  DEL_REQUIRE(n_starts >= 0 && n_starts <= 2, "mesh velocity: restore with " << n_starts << " step starts (0..2)");
  DEL_REQUIRE(x_prev.rows() == x_prev_.rows() && x_start.rows() == x_start_.rows(),
              "mesh velocity: restore of " << x_prev.rows() << " / " << x_start.rows() << " positions for "
                                           << x_start_.rows() << " nodes");
  DEL_REQUIRE(n_starts < 2 || t_start > t_prev, "mesh velocity: restored step starts not increasing");
  have_start_ = n_starts >= 1;
  have_previous_ = n_starts == 2;
  t_prev_ = t_prev;
  t_start_ = t_start;
  x_prev_ = x_prev;
  x_start_ = x_start;
}

void MeshVelocity::difference_velocity(double t0, const Points3& x0, double t, const Points3& x, Points3& u) {
  DEL_REQUIRE(t != t0, "mesh velocity: difference over a zero time interval at t = " << t << " s");
  u.noalias() = (x - x0) / (t - t0);
}

void MeshVelocity::stage_velocity(double t, const Points3& x, Points3& u) const {
  DEL_REQUIRE(have_start_, "mesh velocity: begin_step before stage_velocity");
  DEL_REQUIRE(x.rows() == x_start_.rows() && u.rows() == x.rows(), "mesh velocity: " << x.rows() << " positions / "
                                                                                     << u.rows() << " velocities for "
                                                                                     << x_start_.rows() << " nodes");
  DEL_REQUIRE(t > t_start_, "mesh velocity: stage time " << t << " s not after the step start " << t_start_ << " s");
  if (!have_previous_) {
    difference_velocity(t_start_, x_start_, t, x, u);
    return;
  }
  // Derivative at t2 = t of the Lagrange quadratic through (t0, x_prev), (t1, x_start), (t2, x).
  const double t0 = t_prev_, t1 = t_start_, t2 = t;
  const double c0 = (t2 - t1) / ((t0 - t1) * (t0 - t2));
  // (c1 = (t2 - t0) / ((t1 - t0) (t1 - t2)) = -c0 - c2 is not needed below.)
  const double c2 = 1.0 / (t2 - t1) + 1.0 / (t2 - t0);
  // Written as differences from x_start (c0 + c1 + c2 = 0) to keep the rounding of the
  // positions' large common part out of the velocity.
  u.noalias() = c0 * (x_prev_ - x_start_) + c2 * (x - x_start_);
}

}  // namespace del::motion
