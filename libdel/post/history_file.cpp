#include "libdel/post/history_file.hpp"

#include <sstream>

#include "libdel/core/error.hpp"

namespace del::post {
namespace {

Eigen::MatrixXd read_rows(const h5::Group& g, const std::string& name, std::size_t cols = 0) {
  h5::Dims d;
  const auto v = g.read<double>(name, {0, cols}, &d);
  Eigen::MatrixXd m(d[0], d[1]);
  for (std::size_t i = 0; i < d[0]; ++i)
    for (std::size_t j = 0; j < d[1]; ++j) m(i, j) = v[i * d[1] + j];
  return m;
}

}  // namespace

std::vector<double> History::column(const std::string& name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) {
      std::vector<double> out(series.rows());
      for (Eigen::Index i = 0; i < series.rows(); ++i) out[i] = series(i, j);
      return out;
    }
  std::ostringstream os;
  for (const auto& c : columns) os << ' ' << c;
  DEL_FAIL(bad_input, path << ": /series has no column '" << name << "' (columns:" << os.str() << ")");
}

History read_history_series(const io::InputFile& f) {
  History h;
  h.path = f.path();
  h.columns = f.root().read_strings("series_columns");
  h.series = read_rows(f.root(), "series", h.columns.size());
  if (f.root().has_attr("first_bending_hz")) h.first_bending_hz = f.root().attr_double("first_bending_hz");
  if (f.root().has_attr("root_chord")) h.root_chord = f.root().attr_double("root_chord");
  return h;
}

void read_history_state(const io::InputFile& f, std::vector<double>& time, Eigen::MatrixXd& velocity) {
  const auto state = f.root().open_group("state");
  const Eigen::MatrixXd t = read_rows(state, "time", 1);
  velocity = read_rows(state, "velocity");
  DEL_REQUIRE(velocity.rows() == t.rows(),
              f.path() << ": /state/velocity has " << velocity.rows() << " samples but /state/time " << t.rows());
  time.assign(t.data(), t.data() + t.rows());
}

ModalBasis read_modal_basis(const io::InputFile& modes, int count) {
  const auto& r = modes.root();
  h5::Dims d;
  const auto shapes = r.read<double>("shapes", {0, 0, 0}, &d);  // K x n_nodes x dof_per_node
  const std::size_t k_all = d[0], n_dof = d[1] * d[2];
  const std::size_t k = count > 0 ? std::min<std::size_t>(count, k_all) : k_all;
  ModalBasis b;
  b.shapes.resize(static_cast<Eigen::Index>(n_dof), static_cast<Eigen::Index>(k));
  for (std::size_t m = 0; m < k; ++m)
    for (std::size_t i = 0; i < n_dof; ++i) b.shapes(i, m) = shapes[m * n_dof + i];
  auto labels = r.read_strings("labels");
  auto freq = r.read<double>("frequency_hz", {k_all});
  b.labels.assign(labels.begin(), labels.begin() + static_cast<long>(k));
  b.frequency_hz.assign(freq.begin(), freq.begin() + static_cast<long>(k));
  // The mass matrix, compressed sparse rows, in the DOF order of the shapes.
  const auto mg = r.open_group("mass");
  const auto ptr = mg.read<std::int64_t>("row_ptr", {n_dof + 1});
  const auto col = mg.read<std::int64_t>("col");
  const auto val = mg.read<double>("val", {col.size()});
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(val.size());
  for (std::size_t i = 0; i < n_dof; ++i)
    for (auto p = ptr[i]; p < ptr[i + 1]; ++p) {
      DEL_REQUIRE(col[p] >= 0 && static_cast<std::size_t>(col[p]) < n_dof,
                  mg.where() << "/col: index " << col[p] << " out of range");
      trip.emplace_back(static_cast<int>(i), static_cast<int>(col[p]), val[p]);
    }
  b.mass.resize(static_cast<Eigen::Index>(n_dof), static_cast<Eigen::Index>(n_dof));
  b.mass.setFromTriplets(trip.begin(), trip.end());
  return b;
}

ModalEnergies read_modal_energies(const io::InputFile& f) {
  ModalEnergies m;
  m.labels = f.root().read_strings("labels");
  m.time = f.root().read<double>("time", {0, 1});
  h5::Dims d;
  m.energy = f.root().read<double>("kinetic_energy", {m.time.size(), m.labels.size()}, &d);
  m.velocity = f.root().read<double>("modal_velocity", {m.time.size(), m.labels.size()});
  if (f.root().has("frequency_hz")) m.frequency_hz = f.root().read<double>("frequency_hz", {m.labels.size()});
  return m;
}

}  // namespace del::post
