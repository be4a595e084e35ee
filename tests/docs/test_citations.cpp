// Every page and path the code, the help texts, the docs and the pipelines cite exists in the
// repository, and nothing points outside it: no design note of the engineers (they are not
// shipped), no folder beside the checkout, no issue number (the tracker is not shipped either). A user who follows
// a citation must find the page.
//
// A citation is a repository path (`docs/x.md`, `libdel/foo/README.md`, `pipelines/x.py`, ...),
// checked from the repository root, or a bare page name (`README.md`, `wing.md`), checked in the
// citing file's folder, its parents and docs/ (files CMake generates: in the build tree). Paths with placeholders (`<N>`, `*`) are patterns,
// not citations, and are skipped.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path root = DEL_SOURCE_DIR;
// Files CMake generates (libdel/core/version.hpp) live in the build tree, beside bin/.
const fs::path generated = fs::path(DEL_BIN_DIR).parent_path() / "generated";

// The forbidden names are spelt with a class so that this file does not cite them itself.
const std::regex design_note(R"(\b(WING[S]|METHO[D]|VALIDATIO[N]|ARCHITECTUR[E])\.md\b)");
const std::regex outside(R"(\.\./share[d]|shared/desig[n])");
const std::regex issue_number(R"(\b[Ii]ssue[s]?\s*#?\s*[0-9]+)");
const std::regex repo_path(
    R"(\b((?:docs|libdel|tools|tests|pipelines|data)/[A-Za-z0-9_./<>*{}-]*[A-Za-z0-9_*>}-]\.(?:md|py|sh|hpp|cpp|toml|txt)|Makefile\.runs)\b)");
const std::regex bare_page(R"((^|[^A-Za-z0-9_./-])([A-Za-z0-9_-]+\.md)\b)");

struct Finding {
  std::string where, what;
};

bool scanned(const fs::path& rel) {
  const std::string s = rel.generic_string();
  if (s == "tests/docs/test_citations.cpp") return false;  // it names what it forbids
  const std::string ext = rel.extension().string();
  const std::string name = rel.filename().string();
  return ext == ".cpp" || ext == ".hpp" || ext == ".h" || ext == ".md" || ext == ".py" || ext == ".sh" ||
         ext == ".toml" || ext == ".txt" || name == "Makefile.runs";
}

std::vector<fs::path> files_to_scan() {
  std::vector<fs::path> out;
  for (const char* top : {"tools", "libdel", "docs", "pipelines", "tests", "data"})
    for (const auto& e : fs::recursive_directory_iterator(root / top))
      if (e.is_regular_file() && scanned(fs::relative(e.path(), root))) out.push_back(fs::relative(e.path(), root));
  for (const char* f : {"README.md", "Makefile.runs", "CMakeLists.txt"})
    if (fs::exists(root / f)) out.emplace_back(f);
  return out;
}

bool pattern(const std::string& p) { return p.find_first_of("<>*{}") != std::string::npos; }

bool bare_page_exists(const fs::path& citing, const std::string& name) {
  if (fs::exists(root / "docs" / name)) return true;
  for (fs::path dir = citing.parent_path();; dir = dir.parent_path()) {
    if (fs::exists(root / dir / name)) return true;
    if (dir.empty()) return false;
  }
}

/// The findings in one file's text (`rel`: its path from the repository root).
std::vector<Finding> check_text(const fs::path& rel, const std::string& text) {
  std::vector<Finding> bad;
  std::istringstream is(text);
  int n = 0;
  for (std::string line; std::getline(is, line);) {
    ++n;
    const std::string where = rel.generic_string() + ":" + std::to_string(n);
    std::smatch m;
    if (std::regex_search(line, m, design_note))
      bad.push_back({where, "cites the design note " + m.str(0) + " (not in the repository; cite docs/)"});
    if (std::regex_search(line, m, outside)) bad.push_back({where, "points outside the repository: " + m.str(0)});
    if (std::regex_search(line, m, issue_number))
      bad.push_back({where, "cites an issue number: '" + m.str(0) + "' (say the thing itself or cite docs/)"});
    for (auto it = std::sregex_iterator(line.begin(), line.end(), repo_path); it != std::sregex_iterator(); ++it) {
      const std::string p = (*it)[1];
      if (!pattern(p) && !fs::exists(root / p) && !fs::exists(generated / p))
        bad.push_back({where, "cites " + p + ", which does not exist"});
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), bare_page); it != std::sregex_iterator(); ++it) {
      const std::string p = (*it)[2];
      if (!bare_page_exists(rel, p)) bad.push_back({where, "cites the page " + p + ", which does not exist"});
    }
  }
  return bad;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_citation_exists_and_none_points_outside) {
  const auto files = files_to_scan();
  BOOST_REQUIRE(files.size() > 100u);
  std::size_t n_bad = 0;
  for (const auto& rel : files) {
    std::ifstream f(root / rel);
    std::ostringstream os;
    os << f.rdbuf();
    for (const auto& b : check_text(rel, os.str())) {
      BOOST_ERROR(b.where << ": " << b.what);
      ++n_bad;
    }
  }
  BOOST_TEST_MESSAGE(files.size() << " files scanned, " << n_bad << " bad citations");
}

BOOST_AUTO_TEST_CASE(the_scan_finds_planted_bad_citations) {
  // Each line is a mistake the scan must report; the last two are good citations.
  const std::string planted = std::string("// see ") + "METHO" + "D.md section 7\n" + "// " + "../shar" +
                              "ed/design/notes\n" + "// the goal of " + "iss" + "ue 12\n" +
                              "// docs/no-such-page.md and libdel/none/README.md\n" + "// NO_SUCH_NOTE.md\n" +
                              "// docs/method.md section 7, libdel/io/README.md\n";
  std::set<std::string> lines;
  for (const auto& b : check_text("libdel/io/planted.hpp", planted)) {
    BOOST_TEST_MESSAGE(b.where << ": " << b.what);
    lines.insert(b.where.substr(b.where.rfind(':') + 1));
  }
  BOOST_TEST((lines == std::set<std::string>{"1", "2", "3", "4", "5"}));
}
