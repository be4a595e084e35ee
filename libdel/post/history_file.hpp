#pragma once
// Reading the products post-processing works on: history.h5 (docs/history.md), modes.h5
// (docs/modes.md) and modal-ke.h5 (docs/modal-ke.md).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "libdel/io/product.hpp"
#include "libdel/post/classify.hpp"
#include "libdel/post/modal_energy.hpp"

namespace del::post {

struct History {
  std::vector<std::string> columns;
  Eigen::MatrixXd series;  ///< n x c
  double first_bending_hz = 0, root_chord = 0;
  /// One column of /series by name; fails naming the file and the columns present.
  [[nodiscard]] std::vector<double> column(const std::string& name) const;
  std::string path;
};

History read_history_series(const io::InputFile& f);
/// The sampled structural velocity (k x n_dof) and its times.
void read_history_state(const io::InputFile& f, std::vector<double>& time, Eigen::MatrixXd& velocity);
/// The first `count` modes (0 = all) with the mass matrix from modes.h5.
ModalBasis read_modal_basis(const io::InputFile& modes, int count);
/// Kinetic energy per mode from modal-ke.h5, for the classifier.
ModalEnergies read_modal_energies(const io::InputFile& f);

}  // namespace del::post
