// advfront --import / --export as a user drives them, on the FX-35 tiny tunnel mesh that
// advfront generates: the round trip through every format variant gives back the same
// mesh.h5 (bit for bit with --keep-order, the same cells and faces when renumbered) and the
// same delrun residual after one step; bad files and a wing that is not wing.h5's are refused
// with exit 3 and leave no mesh.h5; delrun takes an imported mesh's other tags with --bc.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "libdel/mesh/import/export.hpp"
#include "tests/import/cli_fixture.hpp"

using namespace importtest;

namespace {

template <class T>
std::vector<T> data(const del::io::InputFile& f, const std::string& name) {
  return f.root().read<T>(name);
}

/// Every dataset of del.mesh/1 that describes the mesh is equal.
void expect_same_mesh_h5(const std::string& a_path, const std::string& b_path) {
  const del::io::InputFile a(a_path, del::io::schema::mesh), b(b_path, del::io::schema::mesh);
  BOOST_TEST(data<double>(a, "nodes") == data<double>(b, "nodes"));
  for (const char* n : {"tets", "edges", "faces", "face_cells", "node_tags", "boundary/faces", "boundary/tags",
                        "boundary/face_index", "boundary/cells"})
    BOOST_TEST(data<std::int32_t>(a, n) == data<std::int32_t>(b, n), n << " differs");
  BOOST_TEST(data<double>(a, "quality/cell_min_dihedral") == data<double>(b, "quality/cell_min_dihedral"));
  BOOST_TEST(a.root().attr_int("n_fixed_nodes") == b.root().attr_int("n_fixed_nodes"));
  BOOST_TEST(a.root().attr_string("fixed_block") == b.root().attr_string("fixed_block"));
}

/// Same mesh up to numbering: the cells as sets of corner coordinates, the boundary faces with
/// their tags, the fixed wing block row for row.
void expect_same_mesh_renumbered(const std::string& a_path, const std::string& b_path) {
  const del::io::InputFile a(a_path, del::io::schema::mesh), b(b_path, del::io::schema::mesh);
  using P = std::array<double, 3>;
  const auto cells = [](const del::io::InputFile& f) {
    const auto x = data<double>(f, "nodes");
    const auto t = data<std::int32_t>(f, "tets");
    std::multiset<std::array<P, 4>> s;
    for (std::size_t c = 0; c < t.size() / 4; ++c) {
      std::array<P, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = {x[3 * t[4 * c + k]], x[3 * t[4 * c + k] + 1], x[3 * t[4 * c + k] + 2]};
      std::sort(q.begin(), q.end());
      s.insert(q);
    }
    return s;
  };
  const auto faces = [](const del::io::InputFile& f) {
    const auto x = data<double>(f, "nodes");
    const auto bf = data<std::int32_t>(f, "boundary/faces");
    const auto tg = data<std::int32_t>(f, "boundary/tags");
    std::set<std::pair<std::array<P, 3>, int>> s;
    for (std::size_t i = 0; i < tg.size(); ++i) {
      std::array<P, 3> q;
      for (int k = 0; k < 3; ++k) q[k] = {x[3 * bf[3 * i + k]], x[3 * bf[3 * i + k] + 1], x[3 * bf[3 * i + k] + 2]};
      std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());  // keeps the orientation
      s.insert({q, tg[i]});
    }
    return s;
  };
  BOOST_TEST((cells(a) == cells(b)));
  BOOST_TEST((faces(a) == faces(b)));
  const auto k = static_cast<std::size_t>(a.root().attr_int("n_fixed_nodes"));
  const auto xa = data<double>(a, "nodes"), xb = data<double>(b, "nodes");
  BOOST_TEST(std::equal(xa.begin(), xa.begin() + 3 * k, xb.begin()));
}

double one_step_residual(const TempDir& d, const std::string& mesh, const std::string& name) {
  const std::string run = d.file("run-" + name);
  BOOST_REQUIRE_EQUAL(run_program(bin + "/delrun " + mesh + " " + d.file("wing.h5") +
                                  " --steady --mach 0.93 --density 0.08 --max-steps 1 -q -o " + run),
                      0);
  const del::io::InputFile flow(run + "/flow.h5", del::io::schema::flow);
  return flow.root().attr_double("residual");
}

}  // namespace

BOOST_AUTO_TEST_CASE(round_trip_through_every_format) {
  TempDir d("roundtrip");
  make_fx35_tiny(d);
  const std::string m = d.file("mesh.h5"), w = d.file("wing.h5");
  const double r0 = one_step_residual(d, m, "generated");
  BOOST_TEST_MESSAGE("generated mesh: one-step residual " << r0);
  const std::vector<std::pair<std::string, std::string>> variants = {{"v22a.msh", "--msh-version 2.2"},
                                                                     {"v22b.msh", "--msh-version 2.2 --binary"},
                                                                     {"v41a.msh", "--msh-version 4.1"},
                                                                     {"v41b.msh", "--msh-version 4.1 --binary"},
                                                                     {"mesh.su2", ""}};
  for (const auto& [file, opts] : variants) {
    BOOST_TEST_CONTEXT(file) {
      BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront -q --export " + m + " -o " + d.file(file) + " " + opts), 0);
      const std::string back = d.file(file + ".h5");
      BOOST_REQUIRE_EQUAL(
          run_program(bin + "/advfront -q --import " + d.file(file) + " " + w + " --keep-order -o " + back), 0);
      expect_same_mesh_h5(m, back);
      const del::io::InputFile in(back, del::io::schema::mesh), wing(w, del::io::schema::wing);
      in.require_made_from("wing", wing);
      // Lineage: the checksum is the file's SHA-256 as the system's sha256sum computes it.
      BOOST_TEST(in.root().attr_string("input.mesh.sha256") ==
                 capture_program("sha256sum " + d.file(file)).out.substr(0, 64));
      BOOST_TEST(in.root().attr_int("import.reoriented_cells") == 0);
      BOOST_TEST(in.root().attr_double("import.wing_match_distance") == 0.0);
    }
  }
  // Same numbering: the same floating-point operations, so the residual is identical.
  const double r_keep = one_step_residual(d, d.file("v41b.msh.h5"), "keep");
  BOOST_TEST(r_keep == r0);
  // Renumbered by the import (reverse Cuthill-McKee of the wing-first mesh): the same cells and
  // faces, and the same residual up to the order of the floating-point sums (1e-9 relative:
  // a few ulps per node summed over ~1e3 nodes, far below any change of the mesh, which would
  // show at 1e-3).
  const std::string renum = d.file("renumbered.h5");
  BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront -q --import " + d.file("mesh.su2") + " " + w + " -o " + renum), 0);
  expect_same_mesh_renumbered(m, renum);
  const double r_renum = one_step_residual(d, renum, "renumbered");
  BOOST_TEST(std::abs(r_renum - r0) <= 1e-9 * std::abs(r0), "residual " << r_renum << " vs " << r0);
}

BOOST_AUTO_TEST_CASE(refusals_exit_3_and_leave_no_mesh) {
  TempDir d("refusals");
  make_fx35_tiny(d);
  const std::string m = d.file("mesh.h5"), w = d.file("wing.h5"), out = d.file("out.h5");
  std::string err;
  const auto refused = [&](const std::string& args, const std::vector<std::string>& words) {
    BOOST_TEST_CONTEXT(args) {
      BOOST_TEST(run_program(bin + "/advfront " + args + " -o " + out, &err) == 3);
      BOOST_TEST(!fs::exists(out));
      BOOST_TEST(!fs::exists(d.file("out.xdmf")));
      for (const auto& word : words) BOOST_TEST(err.find(word) != std::string::npos, "'" << word << "' in: " << err);
    }
  };
  // A wing node moved by 1e-4 m (a mesh made for another wing.h5): the worst distance and where.
  auto vm = del::meshimport::read_mesh_h5(m);
  vm.nodes[3].x() += 1e-4;
  del::meshimport::write_volume_mesh(vm, d.file("moved.su2"));
  refused("--import " + d.file("moved.su2") + " " + w, {"worst distance 0.0001", "wing-surface node 3"});
  // A truncated binary file.
  BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront -q --export " + m + " --binary -o " + d.file("cut.msh")), 0);
  fs::resize_file(d.file("cut.msh"), fs::file_size(d.file("cut.msh")) / 2);
  refused("--import " + d.file("cut.msh"), {"truncated"});
  // An untagged boundary: the ceiling's triangles left out of the file.
  auto open = del::meshimport::read_mesh_h5(m);
  std::vector<std::array<int, 3>> tris;
  std::vector<int> groups;
  for (std::size_t t = 0; t < open.tris.size(); ++t)
    if (open.tri_group[t] != 7) tris.push_back(open.tris[t]), groups.push_back(open.tri_group[t]);
  open.tris = tris;
  open.tri_group = groups;
  del::meshimport::write_volume_mesh(open, d.file("open.msh"));
  refused("--import " + d.file("open.msh"), {"hole"});
  // A hexahedron among the cells (an SU2 file with one VTK 12 element added).
  {
    del::meshimport::write_volume_mesh(del::meshimport::read_mesh_h5(m), d.file("hex.su2"));
    std::ifstream in(d.file("hex.su2"));
    std::ostringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    const auto at = t.find("NELEM= ") + 7, eol = t.find('\n', at);
    const long n = std::stol(t.substr(at, eol - at));
    t.replace(at, eol - at, std::to_string(n + 1) + "\n12 0 1 2 3 4 5 6 7");
    std::ofstream(d.file("hex.su2")) << t;
    refused("--import " + d.file("hex.su2"), {"1 hexahedra", std::to_string(n) + " tetrahedra"});
  }
  // A zero-volume sliver: the first cell replaced by four nodes of the root wall (y = 0, tag 4).
  {
    auto flat = del::meshimport::read_mesh_h5(m);
    std::vector<int> on_root;
    for (std::size_t t = 0; t < flat.tris.size() && on_root.size() < 4; ++t)
      if (flat.tri_group[t] == 4)
        for (int k : flat.tris[t])
          if (on_root.size() < 4 && std::find(on_root.begin(), on_root.end(), k) == on_root.end()) on_root.push_back(k);
    flat.tets[0] = {on_root[0], on_root[1], on_root[2], on_root[3]};
    del::meshimport::write_volume_mesh(flat, d.file("sliver.msh"), "2.2", true);
    refused("--import " + d.file("sliver.msh"), {"tetrahedron 1 ", "zero volume", "centroid ("});
  }
  // A cavity: one cell away from the boundary removed; its faces are boundary faces no group tags.
  {
    auto cav = del::meshimport::read_mesh_h5(m);
    const del::io::InputFile mf(m, del::io::schema::mesh);
    const auto node_tags = mf.root().read<std::int32_t>("node_tags");
    const auto inner = std::find_if(cav.tets.begin(), cav.tets.end(), [&](const std::array<int, 4>& c) {
      return std::all_of(c.begin(), c.end(), [&](int k) { return node_tags[k] == 0; });
    });
    BOOST_REQUIRE(inner != cav.tets.end());
    cav.tets.erase(inner);
    del::meshimport::write_volume_mesh(cav, d.file("cavity.msh"), "4.1", true);
    refused("--import " + d.file("cavity.msh"), {"has no tag", "tetrahedron", "at ("});
  }
  // Unknown extension, unknown tag name.
  refused("--import " + m, {"unknown extension"});
  refused("--import " + d.file("moved.su2") + " --tag sky=7", {"no boundary group"});
}

BOOST_AUTO_TEST_CASE(delrun_runs_other_tags_given_their_kind) {
  TempDir d("bc");
  make_fx35_tiny(d);
  const std::string w = d.file("wing.h5");
  BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront -q --export " + d.file("mesh.h5") + " -o " + d.file("m.su2")), 0);
  // The ceiling imported as tag 9, a tag docs/wings.md does not have.
  const std::string m9 = d.file("m9.h5");
  BOOST_REQUIRE_EQUAL(
      run_program(bin + "/advfront -q --import " + d.file("m.su2") + " " + w + " --tag ceiling=9 -o " + m9), 0);
  const del::io::InputFile f(m9, del::io::schema::mesh);
  const auto tags = f.root().read<std::int32_t>("boundary/tags");
  BOOST_TEST(std::count(tags.begin(), tags.end(), 9) > 0);
  BOOST_TEST(std::count(tags.begin(), tags.end(), 7) == 0);
  const std::string run = bin + "/delrun " + m9 + " " + w + " --steady --mach 0.93 --density 0.08 --max-steps 2 -q ";
  std::string err;
  BOOST_TEST(run_program(run + "-o " + d.file("r0"), &err) == 3);  // tag 9 has no kind
  BOOST_TEST_MESSAGE("no kind: " << err);
  BOOST_TEST(run_program(run + "--bc 9=bogus -o " + d.file("r1"), &err) == 3);  // unknown kind
  BOOST_TEST(err.find("bogus") != std::string::npos, err);
  BOOST_TEST(run_program(run + "--bc 9=far_field --bc 12=slip_wall -o " + d.file("r2"), &err) ==
             3);  // tag not in the mesh
  BOOST_TEST_MESSAGE("unknown tag: " << err);
  BOOST_TEST(run_program(run + "--bc 9=far_field -o " + d.file("r3"), &err) == 0);
  BOOST_TEST(fs::exists(d.file("r3") + "/flow.h5"));
}
