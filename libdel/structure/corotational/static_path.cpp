#include "libdel/structure/corotational/static_path.hpp"

#include <Eigen/SparseCholesky>

#include "libdel/core/error.hpp"

namespace del::corotational {

std::vector<StaticPoint> static_path(const CorotationalPlate& plate, const StaticLoad& load,
                                     const std::vector<double>& factors, const NewtonOptions& options) {
  const auto dofs = structure::DofMap::clamped(plate.mesh());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(plate.n_dofs()), f_ext, f_int;
  std::vector<StaticPoint> path;
  for (const double lambda : factors) {
    StaticPoint pt;
    pt.load_factor = lambda;
    bool converged = false;
    for (int it = 0; it < options.max_iterations; ++it) {
      load(q, f_ext);
      const structure::SparseMatrix k = plate.tangent(q, &f_int);
      const Eigen::VectorXd r = dofs.restrict(lambda * f_ext - f_int);
      const double scale = std::max(dofs.restrict(lambda * f_ext).norm(), 1e-300);
      pt.residual = r.norm() / scale;
      pt.iterations = it;
      if (pt.residual < options.tolerance) {
        converged = true;
        break;
      }
      Eigen::SimplicialLDLT<structure::SparseMatrix> solver(structure::restrict(k, dofs));
      DEL_CHECK(solver.info() == Eigen::Success, "static path: tangent factorisation failed at load factor " << lambda);
      const Eigen::VectorXd dq = solver.solve(r);
      q += dofs.expand(dq);
      // Round-off floor: the residual of a stiff membrane cannot fall below ~1e-16 E h |q|, which
      // can exceed the tolerance for small loads; a vanishing correction then means convergence.
      if (dq.norm() < 1e-12 * std::max(dofs.restrict(q).norm(), 1e-300)) {
        converged = true;
        pt.iterations = it + 1;
        break;
      }
    }
    DEL_CHECK(converged, "static path: Newton did not converge at load factor "
                             << lambda << " (residual " << pt.residual << " after " << options.max_iterations
                             << " iterations)");
    pt.q = q;
    path.push_back(pt);
  }
  return path;
}

}  // namespace del::corotational
