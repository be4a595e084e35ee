// Performance goal (docs/verification.md): a 1-million-cell binary Gmsh mesh imports in under 10 s of CPU
// on one core with a peak memory under 1 GB. The mesh is the structured unit cube of
// cube_fixture.hpp with n = 56 (1,053,696 cells, 185,193 nodes) in Gmsh 4.1 binary; advfront
// --import runs as a child process whose CPU time and peak RSS the kernel reports
// (getrusage RUSAGE_CHILDREN). LABEL validation: ~15-30 s on the shared 2-core VM.
#include <boost/test/unit_test.hpp>

#include <sys/resource.h>

#include "libdel/io/product.hpp"
#include "libdel/mesh/import/export.hpp"
#include "tests/import/cli_fixture.hpp"
#include "tests/import/cube_fixture.hpp"

using namespace importtest;

BOOST_AUTO_TEST_CASE(one_million_cells_under_10_s_and_1_GB) {
  TempDir d("large");
  const int n = 56;
  {
    const auto m = cube::make(n);
    BOOST_REQUIRE_EQUAL(m.tets.size(), 6u * n * n * n);
    del::meshimport::write_volume_mesh(m, d.file("cube.msh"), "4.1", true);
  }
  const std::string out = d.file("cube.h5");
  BOOST_REQUIRE_EQUAL(
      run_program(bin + "/advfront --import " + d.file("cube.msh") + " -o " + out + " 2> " + d.file("log.txt")), 0);
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  const double cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  const double peak_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
  std::ifstream log(d.file("log.txt"));
  for (std::string line; std::getline(log, line);)
    if (line.rfind("CPU s:", 0) == 0 || line.rfind("mesh:", 0) == 0) BOOST_TEST_MESSAGE(line);
  BOOST_TEST_MESSAGE("import of " << 6 * n * n * n << " cells: " << cpu << " s CPU, peak " << peak_mb << " MB");
  BOOST_TEST(cpu < 10.0);
  BOOST_TEST(peak_mb < 1024.0);
  const del::io::InputFile f(out, del::io::schema::mesh);
  BOOST_TEST(f.root().attr_int("n_tets") == 6L * n * n * n);
  BOOST_TEST(f.root().attr_int("n_nodes") == static_cast<std::int64_t>(n + 1) * (n + 1) * (n + 1));
  BOOST_TEST(f.root().attr_int("import.reoriented_cells") == 0);
}
