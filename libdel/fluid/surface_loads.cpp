// Pressure force and moment on a boundary group.
#include "libdel/fluid/surface_loads.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace del::fluid {

PressureLoad pressure_load(const EdgeTopology& topo, const Points3& x, const State& w, double gamma, BoundaryKind kind,
                           double p_ref, const Eigen::Vector3d& moment_ref, const par::Reduction& reduce) {
  // Per counted face: force (3), moment (3), area (1), summed in global face order.
  std::vector<Index> key;
  std::vector<double> item;
  for (std::size_t g = 0; g < topo.group.size(); ++g) {
    if (topo.group[g].kind != kind) continue;
    const auto& face = topo.group[g].face;
    for (Eigen::Index f = 0; f < face.rows(); ++f) {
      if (!topo.group[g].face_counted[static_cast<std::size_t>(f)]) continue;
      double p = 0.0;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int j = 0; j < 3; ++j) {
        p += (pressure(&w(0, face(f, j)), gamma) - p_ref) / 3.0;
        c += x.row(face(f, j)).transpose() / 3.0;
      }
      // The face's area vector from x itself (as EdgeGeometry::update forms it), not from `geom`:
      // the per-step moving mesh leaves the geometry at the step's midpoint while x is its end.
      const Eigen::Vector3d p0 = x.row(face(f, 0)).transpose();
      const Eigen::Vector3d s = 0.5 * (Eigen::Vector3d(x.row(face(f, 1)).transpose()) - p0)
                                          .cross(Eigen::Vector3d(x.row(face(f, 2)).transpose()) - p0);
      const Eigen::Vector3d df = p * s;
      const Eigen::Vector3d dm = (c - moment_ref).cross(df);
      key.push_back(topo.group[g].face_global[static_cast<std::size_t>(f)]);
      item.insert(item.end(), {df.x(), df.y(), df.z(), dm.x(), dm.y(), dm.z(), s.norm()});
    }
  }
  double total[7];
  reduce.ordered_sum(key, item, total);
  PressureLoad load;
  load.force = Eigen::Vector3d(total[0], total[1], total[2]);
  load.moment = Eigen::Vector3d(total[3], total[4], total[5]);
  load.area = total[6];
  return load;
}

}  // namespace del::fluid
