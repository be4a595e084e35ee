// docs/wing.md and a real wing.h5 agree: every dataset the page lists exists with the stated
// rank, fixed extents and element type (type read by h5dump -H, independently of our HDF5
// wrapper); extents named by the same letter agree across datasets; every listed attribute
// exists; and every dataset in the file is listed on the page.
#include <boost/test/unit_test.hpp>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

using del::test::capture_program;
using del::test::run_program;
using del::test::TempDir;

namespace {
const std::string bin = DEL_BIN_DIR "/";

struct Row {
  std::string path;                 // dataset path, or group path for attribute rows
  std::vector<std::string> attrs;   // attribute names (attribute rows only)
  std::vector<std::string> shape;   // extents: numbers or letters
  std::string type;                 // f64, i32, u8, i64, string
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<Row> doc_rows(const std::string& doc) {
  std::vector<Row> rows;
  std::istringstream is(doc);
  const std::regex tick("`([^`]+)`");
  for (std::string line; std::getline(is, line);) {
    if (line.rfind("| `/", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream ls(line.substr(1));
    for (std::string c; std::getline(ls, c, '|');) cells.push_back(trim(c));
    BOOST_REQUIRE_MESSAGE(cells.size() >= 5, "malformed row: " << line);
    Row r;
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(cells[0].begin(), cells[0].end(), tick); it != std::sregex_iterator(); ++it)
      names.push_back((*it)[1]);
    r.path = names.at(0);
    if (cells[0].find(" attrs ") != std::string::npos) r.attrs.assign(names.begin() + 1, names.end());
    if (cells[1] != "scalar") {
      std::istringstream ss(cells[1]);
      for (std::string tok; ss >> tok;)
        if (tok != "x") r.shape.push_back(tok);
    }
    r.type = cells[2];
    rows.push_back(r);
  }
  return rows;
}

std::string h5_type(const std::string& file, const std::string& dataset, const TempDir& d) {
  const std::string out = d.file("h5dump.txt");
  const std::string cmd = "h5dump -H -d " + dataset + " " + file + " > " + out + " 2>&1";
  BOOST_REQUIRE_MESSAGE(run_program(cmd) == 0, "h5dump failed on " << dataset);
  const std::string text = del::test::read_text(out);
  std::smatch m;
  BOOST_REQUIRE(std::regex_search(text, m, std::regex("DATATYPE\\s+(H5T_\\w+)")));
  return m[1];
}

}  // namespace

BOOST_AUTO_TEST_CASE(wing_h5_matches_docs_wing_md) {
  TempDir d;
  const std::string file = d.file("wing.h5");
  const auto r = capture_program(bin + "wingmesh " DEL_SOURCE_DIR "/data/wings/fwing-tdt.toml --resolution tiny -o " + file);
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const auto rows = doc_rows(del::test::read_text(DEL_SOURCE_DIR "/docs/wing.md"));
  BOOST_REQUIRE(rows.size() > 20u);

  const del::io::InputFile in(file, "del.wing", 1);
  const std::map<std::string, std::string> h5types = {
      {"f64", "H5T_IEEE_F64LE"}, {"i32", "H5T_STD_I32LE"}, {"u8", "H5T_STD_U8LE"}};
  std::map<std::string, std::uint64_t> letters;
  std::set<std::string> documented;
  for (const auto& row : rows) {
    const auto slash = row.path.find_last_of('/');
    const std::string group = row.path.substr(0, slash), name = row.path.substr(slash + 1);
    if (!row.attrs.empty()) {
      const auto g = row.path == "/" ? in.root().open_group("/") : in.root().open_group(row.path.substr(1));
      for (const auto& a : row.attrs) {
        BOOST_TEST(g.has_attr(a), row.path << " attribute " << a << " missing");
        if (!g.has_attr(a)) continue;
        if (row.type == "f64") BOOST_CHECK_NO_THROW((void)g.attr_double(a));
        if (row.type == "string") BOOST_CHECK_NO_THROW((void)g.attr_string(a));
        if (row.type == "i64") BOOST_CHECK_NO_THROW((void)g.attr_int(a));
      }
      continue;
    }
    documented.insert(row.path);
    const auto g = group.empty() ? in.root().open_group("/") : in.root().open_group(group.substr(1));
    BOOST_TEST_CONTEXT(row.path) {
      BOOST_REQUIRE(g.has(name));
      const auto dims = g.dims(name);
      BOOST_TEST(dims.size() == row.shape.size());
      for (std::size_t k = 0; k < std::min(dims.size(), row.shape.size()); ++k) {
        const std::string& e = row.shape[k];
        if (std::isdigit(static_cast<unsigned char>(e[0]))) {
          BOOST_TEST(dims[k] == std::stoull(e));
        } else if (letters.count(e)) {
          BOOST_TEST(dims[k] == letters[e], "extent '" << e << "' disagrees with another dataset");
        } else {
          letters[e] = dims[k];
        }
      }
      BOOST_REQUIRE(h5types.count(row.type));
      BOOST_TEST(h5_type(file, row.path, d) == h5types.at(row.type));
    }
  }
  // The other direction: nothing in the file is undocumented.
  const std::string list = d.file("h5ls.txt");
  BOOST_REQUIRE(run_program("h5ls -r " + file + " > " + list) == 0);
  std::istringstream ls(del::test::read_text(list));
  for (std::string line; std::getline(ls, line);) {
    if (line.find(" Dataset ") == std::string::npos) continue;
    const std::string path = line.substr(0, line.find(' '));
    BOOST_TEST(documented.count(path), path << " is in wing.h5 but not in docs/wing.md");
  }
}

BOOST_AUTO_TEST_CASE(xdmf_companion_points_at_real_datasets) {
  // Every DataItem of wing.xdmf names a dataset of wing.h5 (relative file name) whose shape
  // is the DataItem's Dimensions, so ParaView can open it.
  TempDir d;
  const std::string file = d.file("wing.h5");
  const auto r = capture_program(bin + "wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-atm.toml --resolution tiny -o " + file);
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string xdmf = del::test::read_text(d.file("wing.xdmf"));
  BOOST_TEST(xdmf.find("<Xdmf Version=\"3.0\">") != std::string::npos);
  const del::io::InputFile in(file, "del.wing", 1);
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
    const auto r = capture_program(bin + "wingmesh " DEL_SOURCE_DIR "/data/wings/fwing-tdt.toml --resolution tiny -o " + d.file(name));
    BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  }
  for (const char* g : {"/structure", "/surface", "/coupling", "/planform", "/airfoil"}) {
    const std::string cmd = "h5diff -q " + d.file("a.h5") + " " + d.file("b.h5") + " " + g + " " + g;
    BOOST_TEST(run_program(cmd) == 0, g << " differs between two identical runs");
  }
}
