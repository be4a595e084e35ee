#pragma once
// The background size field of the volume mesher: the wanted edge length at any point,
//   h(x) = min( h_max, min_i ( h_i + g |x - x_i| ) ),
// where x_i are the boundary nodes, h_i their surface sizes (mean incident edge length) and g
// the growth rate (size gained per unit distance; g = 0.25 lets an element be about 25 % larger
// than its neighbour one layer further out). The min-plus form is the usual gradation limit of
// mesh-size functions (Persson, "Mesh size functions for implicit geometries and PDE-based
// gradient limiting", Eng. with Computers 22, 2006: the exact solution of |grad h| <= g).
// Evaluated exactly by branch and bound over a kd-tree of the boundary nodes.
#include <Eigen/Core>
#include <vector>

namespace del::advfront {

class SizeField {
 public:
  /// `points` n x 3 and `sizes` n; growth g > 0; h_max caps the field.
  SizeField(std::vector<Eigen::Vector3d> points, std::vector<double> sizes, double growth, double h_max);
  [[nodiscard]] double operator()(const Eigen::Vector3d& x) const { return (*this)(x, h_max_); }
  /// The same value, given an upper bound on it (h(y) + g |x - y| for any y where h(y) is
  /// known: h is Lipschitz with constant g), which prunes most of the search.
  [[nodiscard]] double operator()(const Eigen::Vector3d& x, double upper) const;
  [[nodiscard]] double growth() const { return growth_; }
  [[nodiscard]] double h_max() const { return h_max_; }
  [[nodiscard]] double h_min() const { return h_min_; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    double min_h;
    int begin, end;  // range of pts_
    int left = -1, right = -1;
  };
  int build(int begin, int end, int depth);
  void search(int node, const Eigen::Vector3d& x, double& best) const;

  std::vector<Eigen::Vector3d> pts_;
  std::vector<double> h_;
  std::vector<Node> tree_;
  double growth_, h_max_, h_min_ = 0;
};

}  // namespace del::advfront
