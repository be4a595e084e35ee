// The advfront program end to end: surface mode on MEDIT and Gmsh input, the mesh.h5 schema
// against docs/mesh.md, the XDMF companion, determinism, and the exit codes of bad input.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fixtures.hpp"
#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using del::test::capture_program;
using del::test::TempDir;

const std::string advfront = DEL_BIN_DIR "/advfront ";

void write_gmsh(const del::advfront::Surface& s, const std::string& path) {
  std::ofstream o(path);
  o.precision(17);
  o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << s.nodes.rows() << "\n";
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i)
    o << i + 101 << " " << s.nodes(i, 0) << " " << s.nodes(i, 1) << " " << s.nodes(i, 2) << "\n";  // sparse ids
  o << "$EndNodes\n$Elements\n" << s.tris.rows() << "\n";
  for (Eigen::Index t = 0; t < s.tris.rows(); ++t)
    o << t + 1 << " 2 2 " << s.tags[t] << " 0 " << s.tris(t, 0) + 101 << " " << s.tris(t, 1) + 101 << " "
      << s.tris(t, 2) + 101 << "\n";
  o << "$EndElements\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(surface_mode_writes_the_documented_mesh) {
  TempDir d("advfront-cli");
  const auto s = fixtures::sphere_in_box(0.5, 1);
  del::advfront::write_medit(s, d.file("box.mesh"));
  const auto r = capture_program(advfront + "--surface " + d.file("box.mesh") + " -o " + d.file("mesh.h5") + " 2>&1");
  BOOST_REQUIRE_EQUAL(r.status, 0);
  BOOST_CHECK(r.out.find("min dihedral") != std::string::npos);  // the quality report is printed
  BOOST_CHECK(fs::exists(d.file("mesh.xdmf")));
  del::io::InputFile m(d.file("mesh.h5"), del::io::schema::mesh);
  const auto& root = m.root();
  const auto nodes = root.read<double>("nodes", {0, 3});
  const auto bfaces = root.read<std::int32_t>("boundary/faces", {static_cast<std::uint64_t>(s.tris.rows()), 3});
  const auto tags = root.read<std::int32_t>("boundary/tags");
  // The input triangles come back in input order and numbering (surface mode keeps the input
  // vertices first), as rotations of the input triangles (outward: the fixture is outward).
  for (Eigen::Index t = 0; t < s.tris.rows(); ++t) {
    std::set<int> a{s.tris(t, 0), s.tris(t, 1), s.tris(t, 2)}, b{bfaces[3 * t], bfaces[3 * t + 1], bfaces[3 * t + 2]};
    BOOST_REQUIRE(a == b);
    BOOST_CHECK_EQUAL(tags[t], s.tags[t]);
  }
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i)
    for (int k = 0; k < 3; ++k) BOOST_REQUIRE_EQUAL(nodes[3 * i + k], s.nodes(i, k));
  BOOST_CHECK_EQUAL(root.attr_int("n_fixed_nodes"), s.nodes.rows());

  // docs/mesh.md and the file name the same datasets (h5dump -H lists the file's).
  std::ifstream doc(std::string(DEL_SOURCE_DIR) + "/docs/mesh.md");
  BOOST_REQUIRE(doc);
  std::set<std::string> documented;
  const std::regex row(R"(^\| `(/[a-z_/]+)` \|)");
  for (std::string line; std::getline(doc, line);) {
    std::smatch mm;
    if (std::regex_search(line, mm, row) && line.find(" attrs ") == std::string::npos) documented.insert(mm[1]);
  }
  const std::string dump = capture_program("h5dump -H " + d.file("mesh.h5")).out;
  std::set<std::string> in_file;
  std::vector<std::string> stack;
  std::istringstream ds(dump);
  const std::regex grp(R"(^\s*GROUP \"([^\"]+)\")"), dset(R"(^\s*DATASET \"([^\"]+)\")");
  int depth_groups = 0;
  for (std::string line; std::getline(ds, line);) {
    std::smatch mm;
    if (std::regex_search(line, mm, grp)) {
      const std::string g = mm[1];
      if (g != "/") stack.push_back(g);
      ++depth_groups;
    } else if (std::regex_search(line, mm, dset)) {
      std::string path;
      for (const auto& g : stack) path += "/" + g;
      in_file.insert(path + "/" + std::string(mm[1]));
    } else if (std::regex_search(line, std::regex(R"(^\s{3,}\}$)")) && !stack.empty()) {
      // closing brace of a group at its indentation (datasets close deeper)
      const auto indent = line.find('}');
      if (indent == 3 * stack.size()) stack.pop_back();
    }
  }
  BOOST_CHECK_GT(in_file.size(), 10u);
  for (const auto& p : documented) BOOST_CHECK_MESSAGE(in_file.count(p), "documented but not in the file: " << p);
  for (const auto& p : in_file) BOOST_CHECK_MESSAGE(documented.count(p), "in the file but not documented: " << p);

  // Gmsh 2.2 input of the same surface (sparse node ids) gives the same mesh: determinism and
  // reader agreement at once.
  write_gmsh(s, d.file("box.msh"));
  const auto r2 = capture_program(advfront + "--surface " + d.file("box.msh") + " -o " + d.file("mesh2.h5") + " 2>&1");
  BOOST_REQUIRE_EQUAL(r2.status, 0);
  del::io::InputFile m2(d.file("mesh2.h5"), del::io::schema::mesh);
  BOOST_CHECK(m2.root().read<double>("nodes") == nodes);
  BOOST_CHECK(m2.root().read<std::int32_t>("tets") == root.read<std::int32_t>("tets"));
  BOOST_CHECK(m2.root().read<std::int32_t>("faces") == root.read<std::int32_t>("faces"));
}

BOOST_AUTO_TEST_CASE(bad_input_exits_3_and_leaves_no_mesh) {
  TempDir d("advfront-cli");
  auto open = fixtures::cube(0.5);
  open.tris.conservativeResize(open.tris.rows() - 1, 3);
  open.tags.pop_back();
  del::advfront::write_medit(open, d.file("open.mesh"));
  auto r = capture_program(advfront + "--surface " + d.file("open.mesh") + " -o " + d.file("mesh.h5") + " 2>&1");
  BOOST_CHECK_EQUAL(r.status, 3);
  BOOST_CHECK(r.out.find("open") != std::string::npos && r.out.find("node") != std::string::npos);
  BOOST_CHECK(!fs::exists(d.file("mesh.h5")));
  // A wing file of the wrong schema.
  {
    del::io::OutputFile f(d.file("notwing.h5"), del::io::schema::modes, {"test", "test", ""});
    f.commit();
  }
  r = capture_program(advfront + d.file("notwing.h5") + " -o " + d.file("mesh.h5") + " 2>&1");
  BOOST_CHECK_EQUAL(r.status, 3);
  BOOST_CHECK(r.out.find("del.modes") != std::string::npos || r.out.find("schema") != std::string::npos);
  // Too many nodes for the stated limit.
  del::advfront::write_medit(fixtures::cube(0.1), d.file("cube.mesh"));
  r = capture_program(advfront + "--surface " + d.file("cube.mesh") + " --max-nodes 100 -o " + d.file("mesh.h5") +
                      " 2>&1");
  BOOST_CHECK_EQUAL(r.status, 3);
  BOOST_CHECK(r.out.find("--max-nodes") != std::string::npos);
  BOOST_CHECK(!fs::exists(d.file("mesh.h5")));
}

BOOST_AUTO_TEST_CASE(paranoid_checks_change_no_mesh) {
  // --paranoid tests every new front face against its neighbours; on a sound front it finds
  // nothing and the mesh is the same.
  TempDir d("advfront-paranoid");
  del::advfront::write_medit(fixtures::sphere_in_box(0.5, 1), d.file("box.mesh"));
  const auto plain =
      capture_program(advfront + "--surface " + d.file("box.mesh") + " -o " + d.file("plain.h5") + " 2>&1");
  const auto paranoid = capture_program(advfront + "--surface " + d.file("box.mesh") + " --paranoid -o " +
                                        d.file("paranoid.h5") + " 2>&1");
  BOOST_REQUIRE_EQUAL(plain.status, 0);
  BOOST_REQUIRE_EQUAL(paranoid.status, 0);
  del::io::InputFile a(d.file("plain.h5"), del::io::schema::mesh), b(d.file("paranoid.h5"), del::io::schema::mesh);
  BOOST_CHECK(a.root().read<double>("nodes") == b.root().read<double>("nodes"));
  BOOST_CHECK(a.root().read<std::int32_t>("tets") == b.root().read<std::int32_t>("tets"));
}

BOOST_AUTO_TEST_CASE(sizes_given_must_be_positive) {
  // A --growth or --h-max that is given is used, so one <= 0 is bad input (exit 3), not a
  // silent "not given".
  TempDir d;
  del::advfront::write_medit(fixtures::cube(0.5), d.file("cube.mesh"));
  for (const std::string bad : {"--growth 0", "--growth -0.2", "--h-max 0"}) {
    const auto r = capture_program(advfront + "--surface " + d.file("cube.mesh") + " " + bad + " -o " +
                                   d.file("mesh.h5") + " 2>&1");
    BOOST_CHECK_EQUAL(r.status, 3);
    BOOST_CHECK_MESSAGE(r.out.find(bad.substr(0, bad.find(' '))) != std::string::npos, r.out);
    BOOST_CHECK(!fs::exists(d.file("mesh.h5")));
  }
}
