#include "libdel/post/modal_energy.hpp"

#include "libdel/core/error.hpp"

namespace del::post {

ModalEnergySeries modal_energies(const ModalBasis& basis, const Eigen::Ref<const Eigen::MatrixXd>& velocity) {
  const Eigen::Index n_dof = basis.shapes.rows();
  DEL_REQUIRE(velocity.cols() == n_dof,
              "modal energies: the history has " << velocity.cols() << " structural freedoms, the modes " << n_dof);
  DEL_REQUIRE(basis.mass.rows() == n_dof && basis.mass.cols() == n_dof,
              "modal energies: mass matrix is " << basis.mass.rows() << " x " << basis.mass.cols() << ", expected "
                                                << n_dof << " x " << n_dof);
  ModalEnergySeries s;
  // M phi once, then one dense product for all samples: eta_dot = V (M Phi).
  const Eigen::MatrixXd m_phi = basis.mass * basis.shapes;
  s.modal_velocity = velocity * m_phi;
  s.energy = 0.5 * s.modal_velocity.array().square().matrix();
  const Eigen::MatrixXd mv = (basis.mass * velocity.transpose()).transpose();
  s.total = 0.5 * (velocity.array() * mv.array()).rowwise().sum().matrix();
  s.uncaptured.resize(velocity.rows());
  for (Eigen::Index i = 0; i < velocity.rows(); ++i) {
    const double captured = s.energy.row(i).sum();
    s.uncaptured[i] = s.total[i] > 0 ? 1.0 - captured / s.total[i] : 0.0;
  }
  return s;
}

}  // namespace del::post
