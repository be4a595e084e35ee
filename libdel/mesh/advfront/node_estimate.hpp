#pragma once
// How many nodes a size field will put in a domain, before meshing it: the --max-nodes check,
// and the growth rate that gives a named resolution its node count on any wing.
//
// N = N_surface + (integral over the domain of dV / h(x)^3) / c. The integral is taken over an
// adaptive grid of cells, split until a cell is no larger than twice the local size (the field
// is graded, so a fixed grid either misses the thin sheath at the wing or costs millions of
// evaluations); a cell counts when its centre is in the domain. The volume per node c (in
// units of h^3) is measured on advfront's own meshes: see volume_per_node().
#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "libdel/mesh/advfront/octree.hpp"

namespace del::advfront {

class SizeField;

/// Inside test for a closed triangulation (any orientation): the parity of the crossings of a
/// ray from the point. The ray leaves in a fixed direction tilted off the axes (a box wall or a
/// wing section in an axis plane is never grazed) with a positive y part (in tunnel mode it
/// never reaches the root wall y = 0 from the air). Exact orientation tests; a ray through an
/// edge or vertex exactly, which the tilt makes all but impossible, may miscount, which only
/// affects an estimate.
class RayParity {
 public:
  RayParity(std::vector<Eigen::Vector3d> nodes, std::vector<std::array<int, 3>> tris);
  /// Odd number of crossings: inside the closed surface.
  [[nodiscard]] bool inside(const Eigen::Vector3d& p) const;
  [[nodiscard]] const Box3& box() const { return box_; }

 private:
  std::vector<Eigen::Vector3d> x_;
  std::vector<std::array<int, 3>> tris_;
  Box3 box_;
  std::unique_ptr<BallOctree> tree_;
  mutable std::vector<int> near_;
};

/// Volume per node of advfront's meshes at growth rate g, in units of h^3 (h the background
/// size there): 0.728 exp(-0.806 g). Fitted to 13 tunnel meshes of both wings (tiny, coarse and
/// fine wing files, g 0.13 to 0.8, 1.3 k to 111 k nodes): within 5 % of the node count on all
/// but the smallest (F-Wing tiny, 7.5 %). It falls with g because the front cannot grow its
/// cells by more than 1.4 times the face size per layer, so at large g the mesh lags the field,
/// and because the integral below under-counts more as g grows (5 % at 0.2, 17 % at 0.5).
double volume_per_node(double growth);
/// Surface area per boundary node, in units of h^2 (equilateral triangles: sqrt(3)/2).
inline constexpr double kAreaPerNode = 0.866;

/// The integral of h^-d over the cells of `box` whose centres `in_domain` accepts, d = 3, or
/// d = 2 over a flat box (zero extent along `flat_axis`, a wall). Cells are split while larger
/// than twice the local size.
double inverse_size_integral(const SizeField& size, const Box3& box, int flat_axis,
                             const std::function<bool(const Eigen::Vector3d&)>& in_domain);

/// Nodes a mesh of `size` puts in the domain inside `box` that `in_domain` tells, plus
/// `surface_nodes`.
long estimate_nodes(const SizeField& size, const Box3& box, long surface_nodes,
                    const std::function<bool(const Eigen::Vector3d&)>& in_domain);

}  // namespace del::advfront
