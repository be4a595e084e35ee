#include "libdel/structure/mode_table.hpp"

#include <cstdlib>
#include <sstream>

#include "libdel/core/error.hpp"

namespace del::structure {

Eigen::VectorXd ModeTable::shape(std::size_t k) const {
  DEL_CHECK(k < count, "mode " << k << " of " << count);
  const auto n = static_cast<std::size_t>(n_dofs);
  return Eigen::Map<const Eigen::VectorXd>(shapes.data() + k * n, n_dofs);
}

double ModeTable::first_bending_hz() const {
  for (std::size_t i = 0; i < count; ++i)
    if (labels[i] == "1B") return frequency_hz[i];
  return count ? frequency_hz[0] : 0.0;
}

ModeTable read_mode_table(const io::InputFile& f, Index n_nodes) {
  ModeTable m;
  m.frequency_hz = f.root().read<double>("frequency_hz");
  m.labels = f.root().read_strings("labels");
  m.count = m.frequency_hz.size();
  DEL_REQUIRE(m.labels.size() == m.count,
              f.path() << ": /labels has " << m.labels.size() << " entries, /frequency_hz " << m.count);
  m.shapes = f.root().read<double>("shapes", {m.count, static_cast<std::uint64_t>(n_nodes), 5});
  m.n_dofs = 5 * n_nodes;
  return m;
}

std::size_t find_mode(const ModeTable& m, const std::string& which, const std::string& option,
                      const std::string& path) {
  char* end = nullptr;
  const long k = std::strtol(which.c_str(), &end, 10);
  if (end && *end == '\0' && !which.empty()) {
    DEL_REQUIRE(k >= 1 && static_cast<std::size_t>(k) <= m.count,
                option << " " << which << ": " << path << " has modes 1.." << m.count);
    return static_cast<std::size_t>(k - 1);
  }
  for (std::size_t i = 0; i < m.count; ++i)
    if (m.labels[i] == which) return i;
  std::ostringstream os;
  for (const auto& l : m.labels) os << ' ' << l;
  DEL_FAIL(bad_input,
           option << " '" << which << "': no mode of that label in " << path << " (labels:" << os.str() << ")");
}

}  // namespace del::structure
