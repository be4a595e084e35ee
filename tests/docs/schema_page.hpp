#pragma once
// A product page of docs/ against a real file. A page lists the datasets of its product in table
// rows that start with a path in backticks:
//   | `/group/name` | n x 3 | f64 | m | meaning |
//   | `/a`, `/b` | n x 3, t x 4 | f64, i32 | ... |        (several datasets in one row)
//   | `/group` attrs `x`, `y` | scalar | f64 | ... |       (attributes of a group)
//   | `/rank_<r>/tets` | k x 4 | i32 | ... |              (one dataset per rank r)
// check_against_page() checks both directions: every dataset the page lists exists with the
// stated rank, fixed extents and element type (the type as h5dump -H reports it, independently of
// our HDF5 wrapper), extents named by the same letter agree across datasets, every listed
// attribute exists; and every dataset in the file (h5ls -r) is on the page.
#include <boost/test/unit_test.hpp>

#include <cctype>
#include <cstdlib>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "libdel/io/h5.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace del::test {

/// Runs a program of the build (DEL_BIN_DIR/<args>), capturing its status and both outputs.
inline ProgramRun run_bin(const std::string& args) { return capture_program(std::string(DEL_BIN_DIR) + "/" + args); }

struct PageRow {
  std::string path;                     // dataset path, or group path for attribute rows
  std::vector<std::string> attrs;       // attribute names (attribute rows only)
  std::vector<std::string> attr_types;  // their types
  std::vector<std::string> shape;       // extents: numbers, letters, simple expressions ("5n + 1")
  std::string type;                     // f64, i32, i64, u8, string
};

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

inline std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (std::size_t b; (b = s.find(sep, a)) != std::string::npos; a = b + sep.size())
    out.push_back(trim(s.substr(a, b - a)));
  out.push_back(trim(s.substr(a)));
  return out;
}

/// The part of a page under the heading that starts with `heading` ("## `flow.h5`"), up to the
/// next heading of the same or a higher level; the whole page when `heading` is empty.
inline std::string page_section(const std::string& page, const std::string& heading) {
  if (heading.empty()) return page;
  const auto at = page.find("\n" + heading);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "no heading '" << heading << "' on the page");
  const std::size_t level = heading.find_first_not_of('#');
  std::size_t end = at + 1;
  for (;;) {
    end = page.find("\n#", end + 1);
    if (end == std::string::npos) break;
    const std::size_t l = page.find_first_not_of('#', end + 1) - (end + 1);
    if (l <= level) break;
  }
  return page.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
}

inline std::vector<PageRow> page_rows(const std::string& text) {
  std::vector<PageRow> rows;
  std::istringstream is(text);
  const std::regex tick("`([^`]+)`");
  for (std::string line; std::getline(is, line);) {
    if (line.rfind("| `/", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream ls(line.substr(1));
    for (std::string c; std::getline(ls, c, '|');) cells.push_back(trim(c));
    BOOST_REQUIRE_MESSAGE(cells.size() >= 4, "malformed row: " << line);
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(cells[0].begin(), cells[0].end(), tick); it != std::sregex_iterator(); ++it)
      names.push_back((*it)[1]);
    const bool attrs = cells[0].find(" attr") != std::string::npos;
    if (attrs) {
      PageRow r;
      r.path = names.at(0);
      r.attrs.assign(names.begin() + 1, names.end());
      const auto types = split(cells[2], ",");
      for (std::size_t k = 0; k < r.attrs.size(); ++k)
        r.attr_types.push_back(types.size() == r.attrs.size() ? types[k] : types.front());
      rows.push_back(r);
      continue;
    }
    const auto shapes = split(cells[1], ","), types = split(cells[2], ",");
    for (std::size_t k = 0; k < names.size(); ++k) {
      PageRow r;
      r.path = names[k];
      const std::string shape = shapes.size() == names.size() ? shapes[k] : cells[1];
      if (shape != "scalar")
        for (const auto& e : split(shape, " x ")) r.shape.push_back(e);
      r.type = types.size() == names.size() ? types[k] : types.front();
      rows.push_back(r);
    }
  }
  return rows;
}

/// A page path with its placeholders filled for the file at hand (`<r>` -> rank 0), and a file
/// path turned back into the page's form (`/rank_3/` -> `/rank_<r>/`).
inline std::string instance(const std::string& page_path) {
  return std::regex_replace(page_path, std::regex("<r>"), "0");
}
inline std::string page_form(const std::string& file_path) {
  return std::regex_replace(file_path, std::regex("/rank_[0-9]+(/|$)"), "/rank_<r>$1");
}

inline std::string h5dump_type(const std::string& file, const std::string& dataset, const TempDir& d) {
  const std::string out = d.file("h5dump.txt");
  const std::string cmd = "h5dump -H -d '" + dataset + "' " + file + " > " + out + " 2>&1";
  BOOST_REQUIRE_MESSAGE(run_program(cmd) == 0, "h5dump failed on " << dataset);
  const std::string text = read_text(out);
  std::smatch m;
  BOOST_REQUIRE(std::regex_search(text, m, std::regex("DATATYPE\\s+(H5T_\\w+)")));
  return m[1];
}

/// Checks one extent `e` of the page against `n`, binding letters on first sight.
inline void check_extent(const std::string& e, std::uint64_t n, std::map<std::string, std::uint64_t>& letters) {
  static const std::regex number("[0-9]+"), letter("[A-Za-z_][A-Za-z0-9_]*"),
      linear("([0-9]*)\\s*([A-Za-z_][A-Za-z0-9_]*)\\s*(\\+|−|-)\\s*([0-9]+)");
  std::smatch m;
  if (std::regex_match(e, number)) {
    BOOST_TEST(n == std::stoull(e), "extent " << e << " is " << n << " in the file");
  } else if (std::regex_match(e, letter)) {
    if (letters.count(e))
      BOOST_TEST(n == letters[e], "extent '" << e << "' is " << n << " here, " << letters[e] << " elsewhere");
    else
      letters[e] = n;
  } else if (std::regex_match(e, m, linear) && letters.count(m[2])) {
    const long long a = m[1].length() ? std::stoll(m[1]) : 1, b = std::stoll(m[4]);
    const long long want = a * static_cast<long long>(letters[m[2]]) + (m[3] == "+" ? b : -b);
    BOOST_TEST(static_cast<long long>(n) == want,
               "extent '" << e << "' is " << n << " in the file, " << want << " by the page");
  }  // "…", or an expression of a letter not bound yet: the rank alone is checked
}

/// `file` (an HDF5 product) against the rows of `page_text`; `page` names the page in messages.
inline void check_against_page(const std::string& file, const std::string& page_text, const std::string& page,
                               const TempDir& d, std::size_t min_rows = 3) {
  const auto rows = page_rows(page_text);
  BOOST_REQUIRE_MESSAGE(rows.size() >= min_rows, page << ": only " << rows.size() << " rows found");
  const auto f = h5::File::open_read(file);
  const std::map<std::string, std::string> h5types = {{"f64", "H5T_IEEE_F64LE"},
                                                      {"i32", "H5T_STD_I32LE"},
                                                      {"i64", "H5T_STD_I64LE"},
                                                      {"u8", "H5T_STD_U8LE"},
                                                      {"string", "H5T_STRING"}};
  std::map<std::string, std::uint64_t> letters;
  std::set<std::string> documented;
  for (const auto& row : rows) {
    const std::string path = instance(row.path);
    BOOST_TEST_CONTEXT(page << ": " << row.path) {
      if (!row.attrs.empty()) {
        const auto g = path == "/" ? f.root().open_group("/") : f.root().open_group(path.substr(1));
        for (std::size_t k = 0; k < row.attrs.size(); ++k) {
          const std::string& a = row.attrs[k];
          BOOST_TEST(g.has_attr(a), "attribute " << a << " missing");
          if (!g.has_attr(a)) continue;
          const std::string& t = row.attr_types[k];
          if (t == "f64") BOOST_CHECK_NO_THROW((void)g.attr_double(a));
          if (t == "string") BOOST_CHECK_NO_THROW((void)g.attr_string(a));
          if (t == "i64") BOOST_CHECK_NO_THROW((void)g.attr_int(a));
        }
        continue;
      }
      documented.insert(row.path);
      const auto slash = path.find_last_of('/');
      const std::string group = path.substr(0, slash), name = path.substr(slash + 1);
      const auto g = group.empty() ? f.root().open_group("/") : f.root().open_group(group.substr(1));
      BOOST_TEST(g.has(name), "not in " << file);
      if (!g.has(name)) continue;
      const auto dims = g.dims(name);
      BOOST_TEST(dims.size() == row.shape.size(), "rank " << dims.size() << " in the file");
      for (std::size_t k = 0; k < std::min(dims.size(), row.shape.size()); ++k)
        check_extent(row.shape[k], dims[k], letters);
      BOOST_TEST_REQUIRE(h5types.count(row.type), "unknown type '" << row.type << "'");
      BOOST_TEST(h5dump_type(file, path, d) == h5types.at(row.type));
    }
  }
  // The other direction: nothing in the file is undocumented.
  const std::string list = d.file("h5ls.txt");
  BOOST_REQUIRE(run_program("h5ls -r " + file + " > " + list) == 0);
  std::istringstream ls(read_text(list));
  for (std::string line; std::getline(ls, line);) {
    if (line.find(" Dataset ") == std::string::npos) continue;
    const std::string path = page_form(line.substr(0, line.find(' ')));
    BOOST_TEST(documented.count(path), path << " is in " << file << " but not on " << page);
  }
}

}  // namespace del::test
