// The `modes` program end to end on a wing.h5 this test writes itself (the /structure and
// /material part of docs/wing.md): a valid modes.h5 with the lineage, shapes and mass matrix of
// docs/modes.md, the frequency table on stdout; refusals (exit 3, message naming the fault, no
// output left behind) for a wrong schema, a missing dataset and a missing attribute.
#include <boost/test/unit_test.hpp>
#include <Eigen/SparseCore>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "libdel/io/product.hpp"
#include "plate_cases.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using del::io::InputFile;
using del::io::OutputFile;
using namespace del::structure;

namespace {
const del::io::Provenance prov{"test", "test", ""};
const std::string bin = DEL_BIN_DIR;

using del::test::read_text;
using del::test::run_program;
using del::test::TempDir;

const std::string modes_program = bin + "/modes ";

// What to leave out of the test wing.h5.
enum class Omit { nothing, tris, thickness };

// The FX-35 tunnel plate on 8 x 8 cells, as wingmesh would write its /structure and /material.
void write_wing(const std::string& path, Omit omit = Omit::nothing, const std::string& schema = "del.wing") {
  const PlateMesh m = testing::wing(testing::fx35, 8, 8);
  OutputFile out(path, schema, 1, prov);
  const auto s = out.root().create_group("structure");
  const auto n = static_cast<std::uint64_t>(m.n_nodes()), t = static_cast<std::uint64_t>(m.n_tris());
  s.write("nodes", std::vector<double>(m.nodes.data(), m.nodes.data() + m.nodes.size()), {n, 3});
  if (omit != Omit::tris)
    s.write("tris", std::vector<std::int32_t>(m.tris.data(), m.tris.data() + m.tris.size()), {t, 3});
  s.write("clamped", m.clamped);
  const auto mat = out.root().create_group("material");
  mat.set_attr("youngs_modulus", 71e9);
  mat.set_attr("poisson_ratio", 0.3);
  mat.set_attr("density", 2700.0);
  if (omit != Omit::thickness) mat.set_attr("thickness", 0.004);
  out.commit();
}
}  // namespace

BOOST_AUTO_TEST_CASE(modes_writes_a_valid_modes_file) {
  TempDir d("modes");
  write_wing(d.file("wing.h5"));
  std::string out, err;
  BOOST_REQUIRE(run_program(modes_program + d.file("wing.h5") + " --count 6 -o " + d.file("modes.h5"), &err, &out) ==
                0);
  BOOST_TEST(out.find("frequency_Hz") != std::string::npos, out);
  BOOST_TEST(std::regex_search(out, std::regex(R"(\n\s+1\s+6\.8\d+\s.*1B)")), out);  // 1B near 6.86 Hz
  BOOST_TEST(err.find("81 nodes") != std::string::npos, err);

  const InputFile wing(d.file("wing.h5"), del::io::schema::wing);
  const InputFile modes(d.file("modes.h5"), del::io::schema::modes);
  modes.require_made_from("wing", wing);
  const auto& r = modes.root();
  BOOST_TEST(r.attr_string("dof_layout") == "u,v,w,beta_x,beta_y");
  BOOST_TEST(r.attr_int("dof_per_node") == 5);
  del::h5::Dims dims;
  const auto shapes = r.read<double>("shapes", {6, 81, 5}, &dims);
  const auto freq = r.read<double>("frequency_hz", {6});
  const auto omega = r.read<double>("omega", {6});
  const auto gm = r.read<double>("generalised_mass", {6});
  const auto labels = r.read_strings("labels");
  BOOST_TEST(labels.size() == 6u);
  BOOST_TEST(labels[0] == "1B");
  BOOST_TEST(labels[1] == "1T");
  for (int k = 0; k < 6; ++k) {
    BOOST_TEST(omega[k] == 2 * M_PI * freq[k], boost::test_tools::tolerance(1e-12));
    BOOST_TEST(gm[k] == 1.0, boost::test_tools::tolerance(1e-10));
    if (k) BOOST_TEST(freq[k] >= freq[k - 1]);
  }

  // The stored mass matrix normalises the stored shapes, and the root nodes do not move.
  const auto mg = r.open_group("mass");
  const auto ptr = mg.read<std::int64_t>("row_ptr", {406});
  const auto col = mg.read<std::int64_t>("col");
  const auto val = mg.read<double>("val", {col.size()});
  Eigen::SparseMatrix<double, Eigen::RowMajor> mass(405, 405);
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < 405; ++i)
    for (auto p = ptr[i]; p < ptr[i + 1]; ++p) trip.emplace_back(i, static_cast<int>(col[p]), val[p]);
  mass.setFromTriplets(trip.begin(), trip.end());
  const auto clamped = wing.root().open_group("structure").read<std::uint8_t>("clamped");
  for (int k = 0; k < 6; ++k) {
    const Eigen::Map<const Eigen::VectorXd> phi(shapes.data() + 405 * k, 405);
    for (int j = 0; j < 6; ++j) {
      const Eigen::Map<const Eigen::VectorXd> psi(shapes.data() + 405 * j, 405);
      BOOST_TEST(std::abs(phi.dot(mass * psi) - (j == k ? 1.0 : 0.0)) < 1e-9);
    }
    for (int n = 0; n < 81; ++n)
      if (clamped[n]) BOOST_TEST(phi.segment<5>(5 * n).norm() == 0.0);
  }

  // Every dataset docs/modes.md lists is in the file.
  std::istringstream doc(read_text(std::string(DEL_SOURCE_DIR) + "/docs/modes.md"));
  int listed = 0;
  for (std::string line; std::getline(doc, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(R"(^\| `/([a-z_]+)(/([a-z_]+))?`)"))) continue;
    ++listed;
    BOOST_TEST_CONTEXT(line) {
      BOOST_TEST(r.has(m[1]));
      if (m[3].matched) BOOST_TEST(r.open_group(m[1]).has(m[3]));
    }
  }
  BOOST_TEST(listed >= 9);
}

BOOST_AUTO_TEST_CASE(modes_refuses_bad_input_with_exit_3_and_leaves_nothing) {
  TempDir d("modes");
  std::string err;
  write_wing(d.file("mesh.h5"), Omit::nothing, "del.mesh");
  BOOST_TEST(run_program(modes_program + d.file("mesh.h5") + " -o " + d.file("m1.h5"), &err) == 3);
  BOOST_TEST(err.find("del.wing") != std::string::npos, err);
  BOOST_TEST(err.find("mesh.h5") != std::string::npos, err);

  write_wing(d.file("no-tris.h5"), Omit::tris);
  BOOST_TEST(run_program(modes_program + d.file("no-tris.h5") + " -o " + d.file("m2.h5"), &err) == 3);
  BOOST_TEST(err.find("/structure/tris: dataset is missing") != std::string::npos, err);

  write_wing(d.file("no-h.h5"), Omit::thickness);
  BOOST_TEST(run_program(modes_program + d.file("no-h.h5") + " -o " + d.file("m3.h5"), &err) == 3);
  BOOST_TEST(err.find("'thickness' is missing") != std::string::npos, err);

  BOOST_TEST(run_program(modes_program + d.file("absent.h5") + " -o " + d.file("m4.h5"), &err) == 3);
  BOOST_TEST(err.find("absent.h5") != std::string::npos, err);
  // Nothing new in the folder: no output, no temporary (".m1.h5.tmp.<pid>").
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(d.path())) present.insert(e.path().filename().string());
  BOOST_TEST((present == std::set<std::string>{"mesh.h5", "no-tris.h5", "no-h.h5"}));

  BOOST_TEST(run_program(modes_program + d.file("no-h.h5") + " --count 0 -o " + d.file("m5.h5"), &err) == 2);
  std::string help;
  BOOST_TEST(run_program(modes_program + "--help", nullptr, &help) == 0);
  BOOST_TEST(help.find("modes wing.h5 -o modes.h5") != std::string::npos, help);
  BOOST_TEST(help.find("Hz") != std::string::npos);
}
