#pragma once
// Running the programs from the import tests (tests/support: scratch folders, run_program) and
// the FX-35 tiny chain (wingmesh, advfront tunnel mode) the tests import against.
#include <filesystem>
#include <fstream>
#include <string>

#include <boost/test/unit_test.hpp>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace importtest {

namespace fs = std::filesystem;

using del::test::capture_program;
using del::test::run_program;
using del::test::TempDir;

inline const std::string bin = DEL_BIN_DIR;

/// wing.h5 of the FX-35 (TDT) at the tiny resolution and its tunnel mesh made by advfront.
inline void make_fx35_tiny(const TempDir& d, const std::string& extra_advfront = "") {
  BOOST_REQUIRE_EQUAL(
      run_program(bin + "/wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-tdt.toml --resolution tiny -q -o " +
                  d.file("wing.h5")),
      0);
  BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront " + d.file("wing.h5") + " --resolution tiny -q -o " +
                                  d.file("mesh.h5") + " " + extra_advfront),
                      0);
}

}  // namespace importtest
