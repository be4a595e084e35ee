// docs/wing.md and a real wing.h5 agree (both directions, shapes and types: the checker of every
// product page, tests/docs/schema_page.hpp); the XDMF companion points at real datasets; the
// same input gives the same file.
#include <boost/test/unit_test.hpp>
#include <regex>

#include "libdel/io/product.hpp"
#include "tests/docs/schema_page.hpp"

using del::test::run_bin;
using del::test::TempDir;

BOOST_AUTO_TEST_CASE(wing_h5_matches_docs_wing_md) {
  // The F-Wing here (tests/docs/test_schema_pages.cpp checks the FX-35 file of the chain).
  TempDir d;
  const std::string file = d.file("wing.h5");
  const auto r = run_bin("wingmesh " DEL_SOURCE_DIR "/data/wings/fwing-tdt.toml --resolution tiny -o " + file);
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  del::test::check_against_page(file, del::test::read_text(DEL_SOURCE_DIR "/docs/wing.md"), "docs/wing.md", d, 20);
}

BOOST_AUTO_TEST_CASE(xdmf_companion_points_at_real_datasets) {
  // Every DataItem of wing.xdmf names a dataset of wing.h5 (relative file name) whose shape
  // is the DataItem's Dimensions, so ParaView can open it.
  TempDir d;
  const std::string file = d.file("wing.h5");
  const auto r = run_bin("wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-atm.toml --resolution tiny -o " + file);
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string xdmf = del::test::read_text(d.file("wing.xdmf"));
  BOOST_TEST(xdmf.find("<Xdmf Version=\"3.0\">") != std::string::npos);
  const del::io::InputFile in(file, del::io::schema::wing);
  const std::regex item("<DataItem Dimensions=\"([0-9 ]+)\"[^>]*>wing\\.h5:(/[a-z0-9_/]+)</DataItem>");
  int n = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); it != std::sregex_iterator(); ++it, ++n) {
    const std::string path = (*it)[2];
    const auto slash = path.find_last_of('/');
    const auto dims = in.root().open_group(path.substr(1, slash - 1)).dims(path.substr(slash + 1));
    std::istringstream ds((*it)[1].str());
    std::vector<std::uint64_t> want;
    for (std::uint64_t v; ds >> v;) want.push_back(v);
    BOOST_TEST(dims == want, path);
  }
  BOOST_TEST(n == 8);  // structure: tris, nodes, clamped; surface: tris, nodes, 3 attributes
}

BOOST_AUTO_TEST_CASE(same_input_gives_identical_meshes) {
  // Make reuses products: two runs of the same command must give the same meshes and coupling
  // data bit for bit (only uuid, created and paths may differ). Compared by h5diff.
  TempDir d;
  for (const char* name : {"a.h5", "b.h5"}) {
    const auto r =
        run_bin("wingmesh " DEL_SOURCE_DIR "/data/wings/fwing-tdt.toml --resolution tiny -o " + d.file(name));
    BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  }
  for (const char* g : {"/structure", "/surface", "/coupling", "/planform", "/airfoil"}) {
    const std::string cmd = "h5diff -q " + d.file("a.h5") + " " + d.file("b.h5") + " " + g + " " + g;
    BOOST_TEST(del::test::run_program(cmd) == 0, g << " differs between two identical runs");
  }
}
