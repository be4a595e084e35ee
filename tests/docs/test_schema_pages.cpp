// Every product page of docs/ against a real file of its kind, made by the programs on the tiny
// FX-35 chain a user runs (wingmesh, modes, advfront, partition, delrun steady and coupled with a
// few steps, modal-ke, classify): every dataset the page lists exists with the stated shape and
// type, and every dataset in the file is on the page (schema_page.hpp). verdict.json, the one
// JSON product, is checked key by key against docs/verdict.md.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "libdel/io/product.hpp"
#include "tests/docs/schema_page.hpp"

namespace fs = std::filesystem;
using del::test::check_against_page;
using del::test::page_section;
using del::test::read_text;
using del::test::TempDir;

namespace {

std::string page(const std::string& name) { return read_text(DEL_SOURCE_DIR "/docs/" + name); }

/// The chain, made once for the whole program.
struct Chain {
  TempDir d;
  std::string wing = d.file("wing.h5"), modes = d.file("modes.h5"), mesh = d.file("mesh.h5"),
              part = d.file("part-2x1.h5"), steady = d.file("steady"), run = d.file("run");
  Chain() {
    const std::string air = " --mach 0.93 --density 0.08 ";
    step("wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-tdt.toml --resolution tiny -q -o " + wing);
    step("modes " + wing + " -q -o " + modes);
    step("advfront " + wing + " --resolution tiny -q -o " + mesh);
    step("partition " + mesh + " --parts 2 --ghost-layers 1 -q -o " + part);
    step("delrun " + mesh + " " + wing + " --steady --max-steps 20" + air + "-q -o " + steady);
    step("delrun " + mesh + " " + wing + " " + modes + air + "--start-flow " + steady + "/flow.h5 --max-steps 60 " +
         "--checkpoint-every 30 --state-every 2 -q --no-plot -o " + run);
    step("modal-ke " + run + "/history.h5 " + modes + " -q -o " + run + "/modal-ke.h5");
    // 60 steps are a small part of a first-bending cycle: a made-up short period lets classify
    // write its verdict (undecided) from them; the file, not the class, is under test.
    step("classify " + run + "/history.h5 " + run + "/modal-ke.h5 --period 0.0003 -q -o " + run + "/verdict.json");
  }
  void step(const std::string& cmd) const {
    const auto r = del::test::run_bin(cmd);
    if (r.status != 0) throw std::runtime_error(cmd + ": exit " + std::to_string(r.status) + "\n" + r.err);
  }
  [[nodiscard]] std::string newest_checkpoint() const {
    std::string newest;
    for (const auto& e : fs::directory_iterator(run + "/checkpoints"))
      if (e.path().extension() == ".h5" && e.path().string() > newest) newest = e.path().string();
    return newest;
  }
};

const Chain& chain() {
  static const Chain c;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wing_h5_matches_docs_wing_md) {
  check_against_page(chain().wing, page("wing.md"), "docs/wing.md", chain().d, 20);
}

BOOST_AUTO_TEST_CASE(modes_h5_matches_docs_modes_md) {
  check_against_page(chain().modes, page("modes.md"), "docs/modes.md", chain().d);
}

BOOST_AUTO_TEST_CASE(mesh_h5_matches_docs_mesh_md) {
  check_against_page(chain().mesh, page("mesh.md"), "docs/mesh.md", chain().d, 10);
}

BOOST_AUTO_TEST_CASE(partition_matches_docs_partition_md) {
  check_against_page(chain().part, page("partition.md"), "docs/partition.md", chain().d, 8);
}

BOOST_AUTO_TEST_CASE(flow_h5_matches_docs_run_folder_md) {
  check_against_page(chain().steady + "/flow.h5", page_section(page("run-folder.md"), "## `flow.h5`"),
                     "docs/run-folder.md", chain().d, 10);
}

BOOST_AUTO_TEST_CASE(history_h5_matches_docs_history_md) {
  check_against_page(chain().run + "/history.h5", page("history.md"), "docs/history.md", chain().d);
}

BOOST_AUTO_TEST_CASE(checkpoint_matches_docs_coupled_run_md) {
  const std::string ck = chain().newest_checkpoint();
  BOOST_REQUIRE(!ck.empty());
  check_against_page(ck, page_section(page("coupled-run.md"), "### Checkpoint files"), "docs/coupled-run.md",
                     chain().d);
}

BOOST_AUTO_TEST_CASE(modal_ke_h5_matches_docs_modal_ke_md) {
  check_against_page(chain().run + "/modal-ke.h5", page("modal-ke.md"), "docs/modal-ke.md", chain().d);
}

BOOST_AUTO_TEST_CASE(verdict_json_matches_docs_verdict_md) {
  // Rows "| `key`[, `key`...] | type | units | meaning |"; a key whose meaning starts with
  // "only when" may be absent.
  const auto j = nlohmann::json::parse(read_text(chain().run + "/verdict.json"));
  std::istringstream is(page("verdict.md"));
  const std::regex tick("`([^`]+)`");
  std::set<std::string> documented;
  for (std::string line; std::getline(is, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto cells = del::test::split(line.substr(1, line.size() - 2), "|");
    BOOST_REQUIRE(cells.size() >= 4);
    const std::string type = cells[1];
    const bool optional = cells[3].rfind("only when", 0) == 0;
    for (auto it = std::sregex_iterator(cells[0].begin(), cells[0].end(), tick); it != std::sregex_iterator(); ++it) {
      const std::string key = (*it)[1];
      documented.insert(key);
      BOOST_TEST_CONTEXT("docs/verdict.md: " << key) {
        if (!j.contains(key)) {
          BOOST_TEST(optional, "not in verdict.json");
          continue;
        }
        const auto& v = j[key];
        if (type == "string")
          BOOST_TEST(v.is_string());
        else if (type == "number")
          BOOST_TEST(v.is_number());
        else if (type == "object")
          BOOST_TEST(v.is_object());
        else if (type == "array")
          BOOST_TEST(v.is_array());
        else if (type == "array of strings")
          BOOST_TEST((v.is_array() && (v.empty() || v[0].is_string())));
        else if (type == "[t0, t1]" || type == "[lo, hi]")
          BOOST_TEST((v.is_array() && v.size() == 2));
        else if (type == "bool")
          BOOST_TEST(v.is_boolean());
        else if (type == "number or null")
          BOOST_TEST((v.is_number() || v.is_null()));
        else
          BOOST_ERROR("unknown type '" << type << "'");
      }
    }
  }
  for (const auto& [key, value] : j.items())
    BOOST_TEST(documented.count(key), key << " is in verdict.json but not in docs/verdict.md");
  BOOST_TEST(j["schema"] == del::io::schema::stamp(del::io::schema::verdict));
}
