#pragma once
// Kinetic energy carried by each natural mode (docs/method.md section 8): with mass-normalised modes
// phi_k (phi_k^T M phi_k = 1), eta_dot_k = phi_k^T M q_dot and KE_k = eta_dot_k^2 / 2. The sum
// over all modes is the wing's kinetic energy q_dot^T M q_dot / 2; the share the first K modes
// miss is reported as a check of the basis.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace del::post {

/// The first K modes and the mass matrix they are normalised with (from modes.h5).
struct ModalBasis {
  Eigen::MatrixXd shapes;            ///< n_dof x K, column k = phi_k
  Eigen::SparseMatrix<double> mass;  ///< n_dof x n_dof
  std::vector<std::string> labels;   ///< K
  std::vector<double> frequency_hz;  ///< K
};

struct ModalEnergySeries {
  Eigen::MatrixXd modal_velocity;  ///< n_samples x K, eta_dot (sqrt(kg) m/s)
  Eigen::MatrixXd energy;          ///< n_samples x K, J
  Eigen::VectorXd total;           ///< n_samples, q_dot^T M q_dot / 2, J
  Eigen::VectorXd uncaptured;      ///< n_samples, 1 - sum_k KE_k / total (0 when total is 0)
};

/// `velocity` is n_samples x n_dof (row = one sample of q_dot), in the DOF order of the basis.
ModalEnergySeries modal_energies(const ModalBasis& basis, const Eigen::Ref<const Eigen::MatrixXd>& velocity);

}  // namespace del::post
