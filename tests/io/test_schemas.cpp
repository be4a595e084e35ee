// The schema registry (libdel/io/schemas.hpp) and the one mesh.h5 reader (libdel/mesh/advfront/
// mesh_reader.hpp): products are stamped and opened by the registry's constants, and the reader
// returns the datasets as written and refuses a file whose connectivity names missing nodes.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <set>
#include <string>

#include "libdel/core/error.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"

namespace fs = std::filesystem;
namespace schema = del::io::schema;

namespace {
struct TempDir {
  fs::path p = fs::temp_directory_path() / ("del-schemas-" + del::io::new_uuid());
  TempDir() { fs::create_directories(p); }
  ~TempDir() { fs::remove_all(p); }
  std::string file(const std::string& n) const { return (p / n).string(); }
};
const del::io::Provenance prov{"test", "test", ""};

// One tetrahedron and its four faces; `last_node` replaces the fourth node of the tet.
void write_tet(const std::string& path, std::int32_t last_node) {
  del::io::OutputFile out(path, schema::mesh, prov);
  out.root().write("nodes", std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {4, 3});
  out.root().write("tets", std::vector<std::int32_t>{0, 1, 2, last_node}, {1, 4});
  const auto b = out.root().create_group("boundary");
  b.write("faces", std::vector<std::int32_t>{0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2}, {4, 3});
  b.write("tags", std::vector<std::int32_t>{1, 2, 3, 4});
  out.commit();
}
}  // namespace

BOOST_AUTO_TEST_CASE(every_product_has_its_own_name_and_a_version) {
  std::set<std::string> names;
  for (const auto& s : {schema::wing, schema::modes, schema::mesh, schema::partition, schema::flow, schema::history,
                        schema::checkpoint, schema::modal_ke, schema::verdict}) {
    BOOST_TEST(std::string(s.name).rfind("del.", 0) == 0u, s.name);
    BOOST_TEST(s.version >= 1);
    BOOST_TEST(names.insert(s.name).second, s.name << " twice");
  }
  BOOST_TEST(schema::stamp(schema::verdict) == "del.verdict/1");
}

BOOST_AUTO_TEST_CASE(a_file_stamped_by_the_registry_opens_with_it_and_not_as_another_kind) {
  TempDir d;
  write_tet(d.file("mesh.h5"), 3);
  const del::io::InputFile in(d.file("mesh.h5"), schema::mesh);
  BOOST_TEST(in.root().attr_string("schema") == schema::stamp(schema::mesh));
  BOOST_CHECK_THROW(del::io::InputFile(d.file("mesh.h5"), schema::wing), del::Error);
}

BOOST_AUTO_TEST_CASE(mesh_reader_returns_the_datasets_as_written) {
  TempDir d;
  write_tet(d.file("mesh.h5"), 3);
  const del::io::InputFile in(d.file("mesh.h5"), schema::mesh);
  const auto m = del::advfront::read_mesh(in);
  BOOST_TEST(m.nodes.rows() == 4);
  BOOST_TEST(m.nodes(1, 0) == 1.0);
  BOOST_TEST(m.nodes(3, 2) == 1.0);
  BOOST_TEST(m.tets.rows() == 1);
  BOOST_TEST(m.tets(0, 3) == 3);
  BOOST_TEST(m.boundary_faces.rows() == 4);
  BOOST_TEST(m.boundary_faces(1, 2) == 3);
  BOOST_TEST((m.boundary_tags == std::vector<std::int32_t>{1, 2, 3, 4}));
  const auto v = del::advfront::read_mesh(in, del::advfront::MeshParts::volume);
  BOOST_TEST(v.tets.rows() == 1);
  BOOST_TEST(v.boundary_faces.rows() == 0);
  BOOST_TEST(v.boundary_tags.empty());
}

BOOST_AUTO_TEST_CASE(mesh_reader_refuses_a_tet_with_a_missing_node) {
  TempDir d;
  write_tet(d.file("bad.h5"), 7);
  const del::io::InputFile in(d.file("bad.h5"), schema::mesh);
  try {
    (void)del::advfront::read_mesh(in, del::advfront::MeshParts::volume);
    BOOST_FAIL("a tet naming node 7 of 4 was accepted");
  } catch (const del::Error& e) {
    BOOST_TEST(static_cast<int>(e.code()) == 3);
    BOOST_TEST(std::string(e.what()).find("bad.h5:/tets") != std::string::npos, e.what());
  }
}
