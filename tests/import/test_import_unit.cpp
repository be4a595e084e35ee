// The import library on the structured cube of cube_fixture.hpp, whose numbers are known
// independently (volume 1, counts, which wall each boundary triangle lies on): every format
// variant reads back the same mesh, orientation is repaired and counted, and each kind of bad
// input is refused with exit 3 naming what and where.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/import/checks.hpp"
#include "libdel/mesh/import/export.hpp"
#include "libdel/mesh/import/import_mesh.hpp"
#include "libdel/mesh/import/sha256.hpp"
#include "libdel/mesh/import/tag_map.hpp"
#include "tests/import/cube_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace del::meshimport;

namespace {

using del::test::TempDir;

/// Runs `f`, expects a del::Error with exit 3 whose message contains every word of `words`.
template <class F>
void expect_refused(F&& f, const std::vector<std::string>& words) {
  try {
    f();
    BOOST_ERROR("not refused; expected: " << words.front());
  } catch (const del::Error& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    BOOST_TEST(static_cast<int>(e.code()) == 3);
    for (const auto& w : words)
      BOOST_TEST(std::string(e.what()).find(w) != std::string::npos, "'" << w << "' in: " << e.what());
  }
}

/// Gmsh 2.2 ASCII written here by hand (not by the exporter under test), groups unnamed, so
/// their numbers are the tags. `extra` elements are appended verbatim.
void write_hand_msh22(const VolumeMesh& m, const std::string& path, const std::string& extra = "",
                      int extra_count = 0) {
  std::ofstream o(path);
  o.precision(17);
  o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.nodes.size() << "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    o << 10 * (i + 1) << " " << m.nodes[i].x() << " " << m.nodes[i].y() << " " << m.nodes[i].z() << "\n";  // sparse ids
  o << "$EndNodes\n$Elements\n" << m.tris.size() + m.tets.size() + extra_count << "\n";
  int e = 0;
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    o << ++e << " 2 2 " << m.tri_group[t] << " " << m.tri_group[t] << " " << 10 * (m.tris[t][0] + 1) << " "
      << 10 * (m.tris[t][1] + 1) << " " << 10 * (m.tris[t][2] + 1) << "\n";
  for (const auto& c : m.tets)
    o << ++e << " 4 2 99 1 " << 10 * (c[0] + 1) << " " << 10 * (c[1] + 1) << " " << 10 * (c[2] + 1) << " "
      << 10 * (c[3] + 1) << "\n";
  o << extra << "$EndElements\n";
}

/// SU2 written here by hand, markers named by `names` (group -> marker name).
void write_hand_su2(const VolumeMesh& m, const std::string& path, const std::map<int, std::string>& names,
                    const std::string& extra_elements = "", int extra_count = 0) {
  std::ofstream o(path);
  o.precision(17);
  o << "% hand-written test mesh\nNDIME= 3\nNELEM= " << m.tets.size() + extra_count << "\n";
  for (const auto& c : m.tets) o << "10 " << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << "\n";
  o << extra_elements << "NPOIN= " << m.nodes.size() << "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    o << m.nodes[i].x() << " " << m.nodes[i].y() << " " << m.nodes[i].z() << " " << i << "\n";
  o << "NMARK= " << names.size() << "\n";
  for (const auto& [g, name] : names) {
    std::vector<std::array<int, 3>> f;
    for (std::size_t t = 0; t < m.tris.size(); ++t)
      if (m.tri_group[t] == g) f.push_back(m.tris[t]);
    o << "MARKER_TAG= " << name << "\nMARKER_ELEMS= " << f.size() << "\n";
    for (const auto& t : f) o << "5 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
}

/// The read mesh is the cube: same coordinates bit for bit, same cells, each boundary
/// triangle on the wall its tag names, volume 1.
void expect_cube(VolumeMesh m, const VolumeMesh& ref, const std::vector<TagRule>& rules = {}) {
  BOOST_REQUIRE_EQUAL(m.nodes.size(), ref.nodes.size());
  BOOST_REQUIRE_EQUAL(m.tets.size(), ref.tets.size());
  BOOST_REQUIRE_EQUAL(m.tris.size(), ref.tris.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) BOOST_REQUIRE(m.nodes[i] == ref.nodes[i]);
  for (std::size_t c = 0; c < m.tets.size(); ++c) BOOST_REQUIRE(m.tets[c] == ref.tets[c]);
  const TagMapping tm = map_tags(m, rules);
  const CheckReport rep = check_and_orient(m, tm.tri_tags);
  for (std::size_t t = 0; t < m.tris.size(); ++t) {
    const Vec3 g = (m.nodes[m.tris[t][0]] + m.nodes[m.tris[t][1]] + m.nodes[m.tris[t][2]]) / 3.0;
    BOOST_REQUIRE_EQUAL(tm.tri_tags[t], cube::wall_tag(g));
  }
  // Volume 1 of the unit cube; the sums of 162 cell volumes agree with it to round-off (1e-13).
  BOOST_TEST(std::abs(rep.volume - 1.0) < 1e-13);
  BOOST_TEST(std::abs(rep.enclosed_volume - 1.0) < 1e-13);
  BOOST_TEST(rep.reoriented_cells == 0);
  BOOST_TEST(rep.flipped_triangles == 0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(fixture_counts) {
  const auto m = cube::make(3);
  BOOST_TEST(m.nodes.size() == 64u);
  BOOST_TEST(m.tets.size() == 6u * 27u);
  BOOST_TEST(m.tris.size() == 12u * 9u);
}

BOOST_AUTO_TEST_CASE(every_format_variant_reads_back_the_cube) {
  TempDir d("import-unit");
  const auto ref = cube::make(3);
  for (const auto& [version, binary] :
       std::vector<std::pair<std::string, bool>>{{"2.2", false}, {"2.2", true}, {"4.1", false}, {"4.1", true}}) {
    const std::string f = d.file("cube" + version + (binary ? "b" : "a") + ".msh");
    write_volume_mesh(ref, f, version, binary);
    const VolumeMesh m = read_gmsh(f);
    BOOST_TEST_MESSAGE(f << ": " << m.format);
    BOOST_TEST(m.format == "gmsh " + version + (binary ? " binary" : " ASCII"));
    expect_cube(m, ref);
  }
  write_volume_mesh(ref, d.file("cube.su2"));
  expect_cube(read_su2(d.file("cube.su2")), ref);
  // Hand-written files (independent of the exporter): sparse Gmsh ids, unnamed groups whose
  // numbers are the tags; SU2 markers by name.
  write_hand_msh22(ref, d.file("hand.msh"));
  expect_cube(read_gmsh(d.file("hand.msh")), ref);
  // Rules by group number: inflow and outflow swapped.
  {
    const auto swapped = map_tags(read_gmsh(d.file("hand.msh")), parse_tag_rules({"2=3", "3=2"})).tri_tags;
    for (std::size_t t = 0; t < ref.tris.size(); ++t)
      BOOST_REQUIRE_EQUAL(swapped[t], ref.tri_group[t] == 2 ? 3 : ref.tri_group[t] == 3 ? 2 : ref.tri_group[t]);
  }
  write_hand_su2(ref, d.file("hand.su2"),
                 {{2, "inflow"}, {3, "outflow"}, {4, "symmetry"}, {5, "side"}, {6, "floor"}, {7, "top"}});
  expect_cube(read_su2(d.file("hand.su2")), ref, parse_tag_rules({"side=5", "TOP=7"}));
}

BOOST_AUTO_TEST_CASE(sha256_matches_fips_examples) {
  // FIPS 180-4 / NIST CSRC examples: "abc" and the 448-bit two-block message.
  BOOST_TEST(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  BOOST_TEST(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
             "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  BOOST_TEST(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

BOOST_AUTO_TEST_CASE(negative_cells_and_inward_triangles_are_reoriented_and_counted) {
  auto m = cube::make(3);
  for (int c : {0, 7, 50, 100, 161}) std::swap(m.tets[c][0], m.tets[c][3]);
  for (auto& t : m.tris) std::swap(t[0], t[1]);
  const auto tags = map_tags(m, {}).tri_tags;
  const CheckReport rep = check_and_orient(m, tags);
  BOOST_TEST(rep.reoriented_cells == 5);
  BOOST_TEST(rep.flipped_triangles == 108);
  BOOST_TEST(std::abs(rep.volume - 1.0) < 1e-13);
  for (const auto& t : m.tets) BOOST_TEST(cube::det(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]) > 0);
}

BOOST_AUTO_TEST_CASE(bad_meshes_are_refused_naming_the_place) {
  TempDir d("import-unit");
  const auto ref = cube::make(3);
  const auto check = [](VolumeMesh m) {
    const auto tags = map_tags(m, {}).tri_tags;
    check_and_orient(m, tags);
  };
  // A hexahedron (Gmsh type 5) and, in SU2, prisms and pyramids: which and how many.
  write_hand_msh22(ref, d.file("hex.msh"), "900 5 2 99 1 10 20 30 40 50 60 70 80\n", 1);
  expect_refused([&] { read_gmsh(d.file("hex.msh")); }, {"1 hexahedra", "162 tetrahedra"});
  write_hand_su2(ref, d.file("mixed.su2"), {{2, "inflow"}}, "13 0 1 2 3 4 5\n13 0 1 2 3 4 5\n14 0 1 2 3 4\n", 3);
  expect_refused([&] { read_su2(d.file("mixed.su2")); }, {"2 prisms", "1 pyramids"});
  // A hole: one boundary triangle missing; the message names an edge's nodes and coordinates.
  {
    auto m = ref;
    m.tris.erase(m.tris.begin() + 17);
    m.tri_group.erase(m.tri_group.begin() + 17);
    expect_refused([&] { check(m); }, {"hole", "node", "("});
  }
  // An untagged boundary face: a cavity (one cell of the middle cube removed) leaves open cell
  // faces that no group names, while the tagged boundary stays closed.
  {
    auto m = ref;
    m.tets.erase(m.tets.begin() + 6 * 13);  // cube (1,1,1), the centre one
    expect_refused([&] { check(m); }, {"has no tag", "tetrahedron", "centroid"});
  }
  // Two cubes touching at one corner: every edge has two triangles, but the boundary is
  // pinched at the shared node (1, 1, 1).
  {
    auto a = cube::make(1), b = cube::make(1);
    auto m = a;
    std::vector<int> row_of(b.nodes.size());
    for (std::size_t i = 0; i < b.nodes.size(); ++i) {
      const Vec3 p = b.nodes[i] + Vec3(1, 1, 1);
      if (p == Vec3(1, 1, 1)) {
        row_of[i] = 7;  // a's corner (1, 1, 1)
      } else {
        row_of[i] = static_cast<int>(m.nodes.size());
        m.nodes.push_back(p);
        m.node_ids.push_back(static_cast<long long>(m.nodes.size()));
      }
    }
    BOOST_REQUIRE(a.nodes[7] == Vec3(1, 1, 1));
    for (auto t : b.tets) m.tets.push_back({row_of[t[0]], row_of[t[1]], row_of[t[2]], row_of[t[3]]});
    for (std::size_t t = 0; t < b.tris.size(); ++t) {
      m.tris.push_back({row_of[b.tris[t][0]], row_of[b.tris[t][1]], row_of[b.tris[t][2]]});
      m.tri_group.push_back(b.tri_group[t]);
    }
    expect_refused([&] { check(m); }, {"pinched", "node 8 at (1, 1, 1)"});
  }
  // A zero-volume sliver: three of its nodes on one grid line.
  {
    auto m = ref;
    m.tets[0] = {0, 1, 2, 5};
    expect_refused([&] { check(m); }, {"tetrahedron 1 ", "zero volume", "re-orientation cannot fix"});
  }
  // A duplicate node, used in place of node 5 by one cell.
  {
    auto m = ref;
    m.nodes.push_back(m.nodes[5]);
    m.node_ids.push_back(65);
    for (auto& t : m.tets)
      for (int& k : t)
        if (k == 5) {
          k = 64;
          goto done;
        }
  done:
    expect_refused([&] { check(m); }, {"duplicate nodes", "node 6 ", "node 65 "});
  }
  // An unused node.
  {
    auto m = ref;
    m.nodes.emplace_back(2.0, 2.0, 2.0);
    m.node_ids.push_back(65);
    expect_refused([&] { check(m); }, {"node 65 at (2, 2, 2)", "in no tetrahedron"});
  }
  // A boundary name that is no tag of docs/wings.md: refused with the hint, accepted with --tag.
  write_hand_su2(ref, d.file("names.su2"),
                 {{2, "farfield"}, {3, "outflow"}, {4, "root_wall"}, {5, "far_wall"}, {6, "floor"}, {7, "ceiling"}});
  expect_refused([&] { map_tags(read_su2(d.file("names.su2")), {}); }, {"'farfield'", "--tag farfield=TAG"});
  BOOST_TEST(map_tags(read_su2(d.file("names.su2")), parse_tag_rules({"farfield=2"})).tri_tags.size() == 108u);
  expect_refused(
      [&] {
        map_tags(read_su2(d.file("names.su2")), parse_tag_rules({"farfeild=2", "farfield=2"}));
      },
      {"no boundary group"});
  // Truncated files, in every format: cut in the middle of the nodes or elements.
  for (const auto& [version, binary] :
       std::vector<std::pair<std::string, bool>>{{"2.2", false}, {"2.2", true}, {"4.1", false}, {"4.1", true}}) {
    const std::string f = d.file("t" + version + (binary ? "b" : "a") + ".msh");
    for (double share : {0.3, 0.7, 0.95}) {
      write_volume_mesh(ref, f, version, binary);
      fs::resize_file(f, static_cast<std::uintmax_t>(share * static_cast<double>(fs::file_size(f))));
      expect_refused([&] { read_gmsh(f); }, {f});
    }
  }
  write_volume_mesh(ref, d.file("t.su2"));
  fs::resize_file(d.file("t.su2"), fs::file_size(d.file("t.su2")) * 2 / 3);
  expect_refused([&] { read_su2(d.file("t.su2")); }, {"t.su2"});
}

namespace {

/// The cube's inflow wall (x = 0) posing as a wing surface: its nodes in reverse row order,
/// its triangles with normals into the domain (as wing.h5's point out of the wing, into the air).
WingSurfaceRef inflow_as_wing(const VolumeMesh& m, std::vector<int>& row_of_wing_node) {
  WingSurfaceRef w;
  w.source = "inflow-wing";
  std::vector<int> wing_of(m.nodes.size(), -1);
  for (int i = static_cast<int>(m.nodes.size()) - 1; i >= 0; --i)
    if (m.nodes[i].x() == 0.0) {
      wing_of[i] = static_cast<int>(w.nodes.size());
      w.nodes.push_back(m.nodes[i]);
      row_of_wing_node.push_back(i);
    }
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    if (m.tri_group[t] == 2) w.tris.push_back({wing_of[m.tris[t][0]], wing_of[m.tris[t][2]], wing_of[m.tris[t][1]]});
  std::reverse(w.tris.begin(), w.tris.end());  // an order other than the file's
  return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wing_nodes_match_by_position_and_come_first) {
  TempDir d("import-unit");
  const auto m = cube::make(3);
  std::vector<int> row;
  const WingSurfaceRef w = inflow_as_wing(m, row);
  BOOST_REQUIRE_EQUAL(w.nodes.size(), 16u);  // (n+1)^2 nodes on a wall
  const auto rules = parse_tag_rules({"inflow=1"});
  const auto tags = map_tags(m, rules).tri_tags;
  const WingMatch wm = match_wing(m, tags, w, default_match_tolerance(w));
  BOOST_TEST(wm.mesh_node == row);
  BOOST_TEST(wm.worst_distance == 0.0);
  BOOST_TEST(wm.same_triangles);
  // Through the whole import: the wing block first in wing order, with the wing triangles
  // first in wing order and turned to point out of the domain.
  write_volume_mesh(m, d.file("cube.su2"));
  ImportOptions o;
  o.tag_rules = rules;
  const ImportResult r = import_mesh(d.file("cube.su2"), o, &w, del::Log("test", true));
  BOOST_TEST(r.info.n_fixed_nodes == 16);
  BOOST_TEST(r.info.fixed_block == "wing");
  for (std::size_t i = 0; i < w.nodes.size(); ++i) BOOST_TEST(r.mesh.nodes[i] == w.nodes[i]);
  for (std::size_t t = 0; t < w.tris.size(); ++t) {
    const auto& f = r.topology.boundary_faces[t];
    const auto& g = w.tris[t];
    const bool reversed = (f[0] == g[0] && f[1] == g[2] && f[2] == g[1]) ||
                          (f[0] == g[1] && f[1] == g[0] && f[2] == g[2]) ||
                          (f[0] == g[2] && f[1] == g[1] && f[2] == g[0]);
    BOOST_TEST(reversed, "boundary face " << t);
    BOOST_TEST(r.topology.boundary_tags[t] == 1);
  }
  BOOST_TEST(r.topology.boundary_faces.size() == 108u);
  // Mismatches: a wing node moved 1e-3 m; a wing without one of the mesh's wing nodes; a wing
  // somewhere else entirely (100 m away).
  auto moved = w;
  moved.nodes[5].y() += 1e-3;
  expect_refused([&] { match_wing(m, tags, moved, default_match_tolerance(w)); },
                 {"worst distance 0.001", "wing-surface node 5"});
  auto fewer = w;
  fewer.nodes.pop_back();
  expect_refused([&] { match_wing(m, tags, fewer, default_match_tolerance(w)); },
                 {"which is no node of the wing surface"});
  auto far = w;
  for (auto& p : far.nodes) p.x() += 100.0;
  expect_refused([&] { match_wing(m, tags, far, default_match_tolerance(w)); }, {"worst distance 100"});
}
