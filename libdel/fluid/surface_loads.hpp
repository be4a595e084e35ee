#pragma once
// Pressure force and moment on the faces of one boundary kind (e.g. the wing's moving wall):
// F = sum_f S_f (p_i + p_j + p_l)/3 (exact for the P1 pressure), M = sum_f (c_f - x_ref) x F_f
// with c_f the face centroid (exact moment only for constant pressure per face: the usual
// centroid rule). Force on the body is +F: S_f points out of the fluid, i.e. into the body.
#include <Eigen/Core>

#include "libdel/fluid/edge_geometry.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/parallel/comm.hpp"

namespace del::fluid {

struct PressureLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
};

/// Integrated (p - p_ref) over the faces of `kind`; zero load when no face has that kind. On a
/// rank's local mesh the faces it counts (BoundaryGroup::face_counted) are summed over all ranks
/// in global face order (`reduce.ordered_sum`): the serial bits on any rank count, on every rank.
[[nodiscard]] PressureLoad pressure_load(const EdgeTopology& topo, const Points3& x, const State& w, double gamma,
                                         BoundaryKind kind, double p_ref, const Eigen::Vector3d& moment_ref,
                                         const par::Reduction& reduce);

}  // namespace del::fluid
