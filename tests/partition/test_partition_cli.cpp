// The partition program: writes a file that reads back identical and checks its lineage;
// refuses a partition of another mesh or another rank count, naming the command to rerun.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "libdel/core/error.hpp"
#include "libdel/parallel/partition_file.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {
const del::io::Provenance prov{"test", "test", ""};
void write_mesh(const std::string& path, double shift) {
  // Two unit cubes side by side along y, 5 tets each.
  std::vector<double> x;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 2; ++i) x.insert(x.end(), {double(i), double(j) + shift, double(k)});
  auto id = [](int i, int j, int k) { return i + 2 * (j + 3 * k); };
  std::vector<std::int32_t> t;
  for (int j = 0; j < 2; ++j) {
    const int a = id(0, j, 0), b = id(1, j, 0), c = id(0, j + 1, 0), d = id(1, j + 1, 0);
    const int e = id(0, j, 1), f = id(1, j, 1), g = id(0, j + 1, 1), h = id(1, j + 1, 1);
    t.insert(t.end(), {a, b, d, f, a, d, c, g, a, f, e, g, d, f, h, g, a, d, g, f});
  }
  del::io::OutputFile out(path, del::io::schema::mesh, prov);
  out.root().write("nodes", x, {12, 3});
  out.root().write("tets", t, {10, 4});
  out.commit();
}
}  // namespace

using del::test::run_program;

BOOST_AUTO_TEST_CASE(partition_program_and_lineage) {
  const del::test::TempDir d("part");
  const std::string bin = DEL_BIN_DIR, mesh = d.file("mesh.h5"), other = d.file("other.h5");
  write_mesh(mesh, 0.0);
  write_mesh(other, 0.5);
  std::string err;
  const std::string part = d.file("part-2x1.h5");
  BOOST_REQUIRE(run_program(bin + "/partition " + mesh + " --parts 2 --ghost-layers 1 -o " + part, &err) == 0);
  const del::io::InputFile m(mesh, del::io::schema::mesh), o(other, del::io::schema::mesh),
      pf(part, del::io::schema::partition);
  const auto p = del::par::read_partition(pf, &m, 2);
  BOOST_TEST(p.n_parts == 2);
  BOOST_TEST(p.ranks[0].n_owned() + p.ranks[1].n_owned() == 12);
  try {
    (void)del::par::read_partition(pf, &o, 2);
    BOOST_FAIL("a partition of another mesh was accepted");
  } catch (const del::Error& e) {
    BOOST_TEST(std::string(e.what()).find("rerun: partition " + other + " --parts 2") != std::string::npos, e.what());
  }
  try {
    (void)del::par::read_partition(pf, &m, 4);
    BOOST_FAIL("a partition for another rank count was accepted");
  } catch (const del::Error& e) {
    BOOST_TEST(std::string(e.what()).find("has 2 parts but the run has 4 ranks") != std::string::npos, e.what());
  }
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --parts 2 --ghost-layers 5 -o " + part, &err) == 2);
  BOOST_TEST(run_program(bin + "/partition " + part + " --parts 2 -o " + d.file("x.h5"), &err) == 3);
  BOOST_TEST(err.find("expected 'del.mesh") != std::string::npos, err);
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --parts 9 -o " + d.file("x.h5"), &err) == 3);
  BOOST_TEST(!fs::exists(d.file("x.h5")));
}

// The report writes no partition, and its counts are those of the partition file written for
// the same slab count; bad lists and option mixes are usage errors (exit 2).
BOOST_AUTO_TEST_CASE(partition_report_program) {
  const del::test::TempDir d("part-report");
  const std::string bin = DEL_BIN_DIR, mesh = d.file("mesh.h5"), json = d.file("report.json");
  write_mesh(mesh, 0.0);
  std::string out, err;
  BOOST_REQUIRE(run_program(bin + "/partition " + mesh + " --report 2,3 --report-json " + json, &err, &out) == 0);
  BOOST_TEST(out.find("partition report:") != std::string::npos, out);
  // Nothing written but the report.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d.path())) files += (e.path() != mesh && e.path() != json);
  BOOST_TEST(files == 0);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  BOOST_REQUIRE(j["reports"].size() == 2u);
  BOOST_TEST(j["n_nodes"].get<int>() == 12);
  BOOST_TEST(j["n_tets"].get<int>() == 10);
  const std::string part = d.file("part-2x1.h5");
  BOOST_REQUIRE(run_program(bin + "/partition " + mesh + " --parts 2 -o " + part, &err) == 0);
  const del::io::InputFile m(mesh, del::io::schema::mesh), pf(part, del::io::schema::partition);
  const auto p = del::par::read_partition(pf, &m, 2);
  for (int r = 0; r < 2; ++r) {
    const auto& s = j["reports"][0]["slabs"][r];
    const auto& rp = p.ranks[static_cast<std::size_t>(r)];
    BOOST_TEST(s["owned"].get<int>() == rp.n_owned());
    BOOST_TEST(s["ghosts"].get<int>() == rp.n_local() - rp.n_owned());
    BOOST_TEST(s["sent_nodes"].get<std::size_t>() == rp.send.size());
  }
  for (const char* bad : {"64:2", "2:8:3", "x", "0", "2,,4"}) {
    BOOST_TEST(run_program(bin + "/partition " + mesh + " --report " + bad, &err) == 2, bad);
    BOOST_TEST(err.find("--report") != std::string::npos, err);
  }
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --report 2 --halo-schedule per-stage", &err) == 2);
  BOOST_TEST(err.find("--ghost-layers 2 or more") != std::string::npos, err);
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --report 2 -o " + d.file("x.h5"), &err) == 2);
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --report 2 --parts 2", &err) == 2);
  BOOST_TEST(run_program(bin + "/partition " + mesh, &err) == 2);
  BOOST_TEST(err.find("--report") != std::string::npos, err);
  // More slabs than the mesh can make: bad input, and no report left behind.
  BOOST_TEST(run_program(bin + "/partition " + mesh + " --report 2,9 --report-json " + d.file("r9.json"), &err) == 3);
  BOOST_TEST(!fs::exists(d.file("r9.json")));
  BOOST_TEST(!fs::exists(d.file("x.h5")));
}
